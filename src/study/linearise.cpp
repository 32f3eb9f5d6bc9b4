// The connections' linearised stiffness (linearise.hpp: method, sign, DOFs, what is left out).
#include "study/linearise.hpp"

#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>

#include <Eigen/Geometry>

#include "mooring/catenary.hpp"
#include "mooring/line.hpp"

namespace abreast::study {

namespace {

using mbd::Mat3;
using mbd::Vec3;

bool is_connection(const std::string& type) {
  return type == "hawser" || type == "fender" || type == "spring" || type == "linear";
}

// The force a line of equivalent catenary `cat` exerts on its fairlead at x_F, anchor at `anchor`.
Vec3 catenary_force(const mooring::CatenaryLine& cat, const Vec3& anchor, const Vec3& x_F) {
  const Eigen::Vector2d dh(x_F.x() - anchor.x(), x_F.y() - anchor.y());
  const double X = dh.norm(), Z = x_F.z() - anchor.z();
  const mooring::CatenarySolution sol = mooring::solve_catenary(cat, X, Z);
  Vec3 F(0.0, 0.0, -sol.V_fairlead);
  if (X > 0) F.head<2>() = -sol.H * dh / X;
  return F;
}

}  // namespace

ConnectionStiffness connection_stiffness(const io::Scenario& s, const mbd::Simulator& sim, const LinearisationOptions& options) {
  if (!s.floating) throw std::invalid_argument("connection_stiffness: the scenario has no floating bodies (expected hydrodynamics)");
  if (!(options.translation_step > 0) || !(options.rotation_step > 0))
    throw std::invalid_argument("connection_stiffness: finite-difference steps must be positive (expected > 0)");
  const hydro::Database& db = s.floating->database;
  const int n = db.n_dofs();
  const std::size_t nb = sim.state().size();

  // Rest poses, zero velocities.
  std::vector<mbd::BodyState> bodies(sim.state());
  std::vector<mbd::Pose> poses(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    bodies[b].velocity.setZero();
    bodies[b].angular_velocity.setZero();
    poses[b].c = bodies[b].position;
    poses[b].R = bodies[b].orientation.toRotationMatrix();
  }
  std::vector<int> address(nb);
  for (std::size_t b = 0; b < nb; ++b) address[b] = sim.dof_address(static_cast<int>(b));

  ConnectionStiffness out;
  out.stiffness = Eigen::MatrixXd::Zero(n, n);
  out.dof_names = db.dof_names;
  if (s.arms)
    for (const auto& arm : s.arms->arms)
      for (int b : {arm.riser, arm.inboard, arm.outboard}) out.arm_mass += s.model.bodies[static_cast<std::size_t>(b)].mass;

  // Generalized force (engine layout) of one element at `ps`.
  Eigen::VectorXd f(sim.dof_count());
  const auto force_of = [&](const std::function<void(const std::vector<mbd::Pose>&, mbd::GeneralizedForce&)>& add,
                            const std::vector<mbd::Pose>& ps) {
    f.setZero();
    mbd::GeneralizedForce g(f, ps, address);
    add(ps, g);
    return Eigen::VectorXd(f);
  };
  // C_ext of one element by central differences over the floating bodies' DOFs.
  const auto linearise = [&](const std::function<void(const std::vector<mbd::Pose>&, mbd::GeneralizedForce&)>& add) {
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
    for (const auto& fj : s.floating->bodies) {
      const auto bj = static_cast<std::size_t>(fj.model_body);
      for (int k = 0; k < 6; ++k) {
        const double h = k < 3 ? options.translation_step : options.rotation_step;
        Eigen::VectorXd fp, fm;
        for (int sgn : {1, -1}) {
          std::vector<mbd::Pose> ps = poses;
          if (k < 3) ps[bj].c[k] += sgn * h;
          else ps[bj].R = mbd::quat_exp(sgn * h * Vec3::Unit(k - 3)).toRotationMatrix() * poses[bj].R;  // exp([θ]×)
          (sgn > 0 ? fp : fm) = force_of(add, ps);
        }
        const Eigen::VectorXd df = -(fp - fm) / (2 * h);
        for (const auto& fi : s.floating->bodies)
          K.block<6, 1>(6 * fi.database_body, 6 * fj.database_body + k) =
              df.segment<6>(address[static_cast<std::size_t>(fi.model_body)]);
      }
    }
    return K;
  };

  for (int e = 0; e < sim.element_count(); ++e) {
    const mbd::Force& el = sim.element(e);
    std::function<void(const std::vector<mbd::Pose>&, mbd::GeneralizedForce&)> add;
    if (is_connection(el.type())) {
      std::shared_ptr<mbd::Force> copy(el.clone());  // add_forces records its magnitude: work on a copy
      add = [copy, &bodies](const std::vector<mbd::Pose>& ps, mbd::GeneralizedForce& g) {
        copy->add_forces(mbd::ForceState(0.0, ps, bodies), g);
      };
    } else if (const auto* line = dynamic_cast<const mooring::MooringLine*>(&el)) {
      const mooring::LineSpec& spec = line->spec();
      const int b = spec.fairlead.body;
      if (b < 0) continue;  // a fairlead on the ground moves no floating DOF
      const mbd::Body& b0 = s.model.bodies[static_cast<std::size_t>(b)];
      const Vec3 p_B = spec.fairlead.body_axes ? spec.fairlead.point
                                               : Vec3(b0.orientation.toRotationMatrix().transpose() * (spec.fairlead.point - b0.position));
      const mooring::CatenaryLine cat = mooring::equivalent_catenary(spec);
      const Vec3 anchor = spec.anchor;
      add = [b, p_B, cat, anchor](const std::vector<mbd::Pose>& ps, mbd::GeneralizedForce& g) {
        const mbd::Pose& P = ps[static_cast<std::size_t>(b)];
        const Vec3 x = P.c + P.R * p_B;
        g.add_force_at(b, catenary_force(cat, anchor, x), x);
      };
    } else {
      continue;
    }
    ElementStiffness es{el.name(), el.type(), linearise(add)};
    out.stiffness += es.stiffness;
    out.elements.push_back(std::move(es));
  }
  return out;
}

}  // namespace abreast::study
