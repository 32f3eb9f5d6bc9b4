// See line.hpp and docs/theory_mooring.md.
#include "mooring/line.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "mooring/catenary.hpp"

namespace abreast::mooring {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// A node within this distance (m) above the bed at t = 0 starts in contact (a catenary's
/// grounded part lies on the bed to round-off).
constexpr double kContactStartGap = 1e-9;
/// The largest strain a line without an MBL may be given at t = 0 (10 %: beyond what chain,
/// wire or polyester carry before breaking).
constexpr double kMaxStrainWithoutMbl = 0.1;
/// Passes of the contact active set that may engage points; later passes only release (so
/// that a set cycling between two states ends).
constexpr int kEngagePasses = 3;

void spook(double k, double tau, double h, double& sigma, double& upsilon, double& a) {
  const double d = tau / h;
  upsilon = 1.0 / (1.0 + 4.0 * d);
  a = 4.0 * upsilon / h;
  sigma = 4.0 / (h * h * k * (1.0 + 4.0 * d));
}

}  // namespace

Vec3 Current::at(double zz) const {
  if (z.empty()) return Vec3::Zero();
  if (zz <= z.front()) return velocity.front();
  if (zz >= z.back()) return velocity.back();
  const auto it = std::upper_bound(z.begin(), z.end(), zz);
  const auto i = static_cast<std::size_t>(it - z.begin());
  const double t = (zz - z[i - 1]) / (z[i] - z[i - 1]);
  return (1.0 - t) * velocity[i - 1] + t * velocity[i];
}

int LineSpec::element_count() const {
  int n = 0;
  for (const Segment& s : segments) n += s.elements;
  return n;
}

double LineSpec::length() const {
  double L = 0.0;
  for (const Segment& s : segments) L += s.length;
  return L;
}

void LineSpec::validate() const {
  auto fail = [this](const std::string& what) {
    throw std::invalid_argument(fmt::format("line '{}': {}", name, what));
  };
  if (segments.empty()) fail("has no segments (expected at least one)");
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const LineType& t = s.type;
    const std::string where = fmt::format("segment {} (type '{}')", i + 1, t.name);
    if (!(s.length > 0.0) || !std::isfinite(s.length)) fail(fmt::format("{}: length {} (expected > 0 m)", where, s.length));
    if (s.elements < 1) fail(fmt::format("{}: elements {} (expected ≥ 1)", where, s.elements));
    if (!(t.EA > 0.0) || !std::isfinite(t.EA)) fail(fmt::format("{}: EA {} (expected > 0 N)", where, t.EA));
    if (!(t.mass_per_length > 0.0)) fail(fmt::format("{}: mass_per_length {} (expected > 0 kg/m)", where, t.mass_per_length));
    if (!(t.diameter >= 0.0)) fail(fmt::format("{}: diameter {} (expected ≥ 0 m)", where, t.diameter));
    if (!(t.EI >= 0.0) || !std::isfinite(t.EI)) fail(fmt::format("{}: EI {} (expected ≥ 0 N·m²)", where, t.EI));
    if (!(t.Cd >= 0.0 && t.Cd_axial >= 0.0 && t.Ca >= 0.0 && t.Ca_axial >= 0.0))
      fail(fmt::format("{}: a negative drag or added-mass coefficient (expected ≥ 0)", where));
    if (!(t.damping_time >= 0.0)) fail(fmt::format("{}: damping_time {} (expected ≥ 0 s)", where, t.damping_time));
  }
  if (!seabed.present) return;
  if (std::abs(seabed.normal.norm() - 1.0) > 1e-9) fail("seabed normal is not a unit vector");
  if (!(seabed.stiffness > 0.0)) fail(fmt::format("seabed stiffness {} (expected > 0 Pa/m)", seabed.stiffness));
  if (!(seabed.damping >= 0.0 && seabed.friction >= 0.0 && !(seabed.friction_axial < 0.0)))
    fail("seabed damping and friction must be ≥ 0");
  if (seabed.normal.dot(anchor - seabed.point) < -1e-6)
    fail(fmt::format("anchor [{}, {}, {}] is below the seabed", anchor.x(), anchor.y(), anchor.z()));
}

double submerged_weight(const LineType& t, double rho, double g) {
  return (t.mass_per_length - rho * 0.25 * kPi * t.diameter * t.diameter) * g;
}

CatenaryLine equivalent_catenary(const LineSpec& spec) {
  CatenaryLine c;
  c.length = spec.length();
  double w_sum = 0.0;
  c.EA = std::numeric_limits<double>::infinity();
  for (const Segment& s : spec.segments) {
    w_sum += submerged_weight(s.type, spec.rho, spec.g) * s.length;
    c.EA = std::min(c.EA, s.type.EA);
  }
  c.weight = w_sum / c.length;
  return c;
}

Vec3 anchor_for_pretension(const LineSpec& spec, const Vec3& x_F, double T) {
  const Vec3 d = spec.anchor - x_F;
  const Vec3 bearing(d.x(), d.y(), 0.0);
  if (bearing.norm() <= 1e-9 * spec.length())
    throw std::invalid_argument(fmt::format("line '{}': the anchor is straight below the fairlead, so a pretension has no "
                                            "bearing to move it along (expected an anchor off to one side)",
                                            spec.name));
  const double Z = x_F.z() - spec.anchor.z();
  double X = 0.0;
  try {
    X = span_for_tension(equivalent_catenary(spec), Z, T);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("line '{}': pretension {} N: {}", spec.name, T, e.what()));
  }
  const Vec3 e = bearing.normalized();
  return Vec3(x_F.x() + X * e.x(), x_F.y() + X * e.y(), spec.anchor.z());
}

MooringLine::MooringLine(LineSpec spec) : Force(spec.name, {spec.fairlead.body}), spec_(std::move(spec)) {}

void MooringLine::validate(int n_bodies) const {
  Force::validate(n_bodies);
  spec_.validate();
}

Vec3 MooringLine::fairlead_target(double t) const {
  Vec3 x = fairlead0_ + spec_.fairlead_velocity * t;
  if (spec_.fairlead_period > 0.0) x += spec_.fairlead_amplitude * std::sin(2.0 * kPi * t / spec_.fairlead_period);
  return x;
}

void MooringLine::setup(const mbd::ForceState& s0, double h) {
  h_ = h;
  spec_.validate();
  attached_ = spec_.fairlead.body >= 0;
  const Vec3 x_F = s0.global(spec_.fairlead);
  if (attached_) fairlead_B_ = s0.in_body_axes(spec_.fairlead);
  fairlead0_ = x_F;
  const Seabed& bed = spec_.seabed;
  if (bed.present && bed.normal.dot(x_F - bed.point) < -1e-6)
    throw std::invalid_argument(fmt::format("line '{}': the fairlead [{}, {}, {}] is below the seabed", name(), x_F.x(),
                                            x_F.y(), x_F.z()));
  const double L = spec_.length();
  const double span = (x_F - spec_.anchor).norm();
  // A taut line may be stretched, but not beyond what it can carry: the strain the span asks
  // for must stay below MBL/EA of its weakest segment (kMaxStrainWithoutMbl without an MBL).
  double max_strain = std::numeric_limits<double>::infinity();
  for (const Segment& sg : spec_.segments)
    max_strain = std::min(max_strain, std::isnan(sg.type.mbl) ? kMaxStrainWithoutMbl : sg.type.mbl / sg.type.EA);
  if (span > L * (1.0 + max_strain))
    throw std::invalid_argument(fmt::format(
        "line '{}': length {} m is shorter than the anchor–fairlead distance {:.6g} m (strain {:.3g}; expected at most "
        "{:.3g}, MBL/EA)",
        name(), L, span, span / L - 1.0, max_strain));
  // Elements and nodes.
  types_.clear();
  elements_.clear();
  arc_.assign(1, 0.0);
  for (const Segment& s : spec_.segments) {
    types_.push_back(s.type);
    for (int e = 0; e < s.elements; ++e) {
      Element el;
      el.first = 6 * static_cast<int>(elements_.size());
      el.L = s.length / s.elements;
      el.type = static_cast<int>(types_.size()) - 1;
      elements_.push_back(el);
      arc_.push_back(arc_.back() + el.L);
    }
  }
  const int nn = static_cast<int>(arc_.size());
  const int n = 6 * nn;
  node_length_.assign(static_cast<std::size_t>(nn), 0.0);
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    node_length_[e] += 0.5 * elements_[e].L;
    node_length_[e + 1] += 0.5 * elements_[e].L;
  }
  for (const Clump& c : spec_.clumps)
    if (c.node < 0 || c.node >= nn)
      throw std::invalid_argument(fmt::format("line '{}': clump at node {} (expected 0 … {})", name(), c.node, nn - 1));
  // Initial shape.
  q_.setZero(n);
  v_.setZero(n);
  if (!spec_.initial_position.empty()) {
    if (static_cast<int>(spec_.initial_position.size()) != nn || static_cast<int>(spec_.initial_gradient.size()) != nn)
      throw std::invalid_argument(fmt::format("line '{}': {} initial positions and {} gradients (expected {} nodes)", name(),
                                              spec_.initial_position.size(), spec_.initial_gradient.size(), nn));
    for (int i = 0; i < nn; ++i) {
      q_.segment<3>(6 * i) = spec_.initial_position[static_cast<std::size_t>(i)];
      q_.segment<3>(6 * i + 3) = spec_.initial_gradient[static_cast<std::size_t>(i)];
    }
  } else {
    // The elastic catenary of an equivalent uniform line (length-weighted weight, the
    // softest EA) in the vertical plane through anchor and fairlead; a straight line when
    // it is taut.
    const CatenaryLine equivalent = equivalent_catenary(spec_);
    const double w = equivalent.weight, EA = equivalent.EA;
    const Vec3 d = x_F - spec_.anchor;
    const double Z = d.z();
    const Vec3 horiz(d.x(), d.y(), 0.0);
    const double X = horiz.norm();
    bool done = false;
    if (w > 0.0 && Z > 0.0 && L > span * (1.0 + 1e-9) && std::abs(bed.normal.z() - 1.0) < 1e-12) {
      CatenaryLine cl;
      cl.length = L;
      cl.weight = w;
      cl.EA = EA;
      CatenarySolution sol;
      bool hangs = true;
      try {
        sol = solve_catenary(cl, X, Z);
      } catch (const std::invalid_argument&) {
        hangs = false;  // too slack to hang from the anchor: the straight start below
      }
      // Without a seabed only a fully suspended catenary is a shape the line can take.
      if (hangs && (bed.present || sol.grounded_length == 0.0)) {
        const Vec3 ex = X > 0.0 ? Vec3(horiz / X) : Vec3::UnitX();
        for (int i = 0; i < nn; ++i) {
          // Summed element lengths may pass L by round-off; the catenary refuses s > L.
          const CatenaryPoint p = catenary_point(cl, sol, std::min(arc_[static_cast<std::size_t>(i)], L));
          q_.segment<3>(6 * i) = spec_.anchor + p.x * ex + p.z * Vec3::UnitZ();
          q_.segment<3>(6 * i + 3) = p.dx_ds * ex + p.dz_ds * Vec3::UnitZ();
        }
        q_.segment<3>(6 * (nn - 1)) = x_F;  // exactly on the fairlead
        done = true;
      }
    }
    // A slack line without a seabed has no starting shape here: a straight start is in
    // compression and buckles without a bed to catch it (the settle diverges).
    if (!done && !bed.present && L > span * (1.0 + 1e-9) && w > 0.0)
      throw std::invalid_argument(fmt::format(
          "line '{}': {} m of line over a span of {:.6g} m with no seabed has no starting shape (expected a taut line, a "
          "seabed, or initial positions)",
          name(), L, span));
    if (!done) {
      // Straight: |r′| = span / L (≥ 1 when taut; a slack line on a sloped bed starts in
      // compression and settles onto the bed).
      const Vec3 t = d / L;
      for (int i = 0; i < nn; ++i) {
        q_.segment<3>(6 * i) = spec_.anchor + t * arc_[static_cast<std::size_t>(i)];
        q_.segment<3>(6 * i + 3) = t;
      }
    }
  }
  // Constant mass and gravity less buoyancy.
  mass_.resize(n);
  f_grav_.setZero(n);
  const Vec3 down = -Vec3::UnitZ();
  for (const Element& el : elements_) {
    const LineType& t = types_[static_cast<std::size_t>(el.type)];
    const Eigen::Matrix4d m = t.mass_per_length * ancf::mass_pattern(el.L);
    ancf::Mat12 M = ancf::Mat12::Zero();
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) M.block<3, 3>(3 * a, 3 * b) = m(a, b) * Eigen::Matrix3d::Identity();
    mass_.add_lower_block(el.first, M);
    const double w = submerged_weight(t, spec_.rho, spec_.g);
    const ancf::Weights lp = ancf::load_pattern(el.L);
    f_grav_.segment<12>(el.first) += ancf::spread(lp, w * down);
  }
  for (const Clump& c : spec_.clumps) {
    for (int k = 0; k < 3; ++k) mass_.at(6 * c.node + k, 6 * c.node + k) += c.mass;
    f_grav_.segment<3>(6 * c.node) += c.submerged_weight * down;
  }
  // Rows.
  quad_ = ancf::gauss(spec_.axial_points);
  {
    // Largest eigenvalue of ∫S′ᵀS′ against ∫SᵀS on a unit element (the string's highest
    // element mode, ω² = c T / (μ ℓ²)).
    Eigen::Matrix4d K = Eigen::Matrix4d::Zero();
    for (int g = 0; g < quad_.n; ++g) {
      const ancf::Weights d1 = ancf::shape_d1(quad_.xi[static_cast<std::size_t>(g)], 1.0);
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) K(a, b) += quad_.w[static_cast<std::size_t>(g)] * d1[static_cast<std::size_t>(a)] * d1[static_cast<std::size_t>(b)];
    }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix4d> ges(K, ancf::mass_pattern(1.0), Eigen::EigenvaluesOnly);
    transverse_eigen_ = ges.eigenvalues().maxCoeff();
  }
  const double relax = spec_.relaxation_steps * h;
  axial_.clear();
  bending_.clear();
  for (const Element& el : elements_) {
    const LineType& t = types_[static_cast<std::size_t>(el.type)];
    const double tau = t.damping_time > 0.0 ? t.damping_time : relax;
    for (int g = 0; g < quad_.n; ++g) {
      Row r;
      r.offset = el.first;
      r.k = t.EA * quad_.w[static_cast<std::size_t>(g)] * el.L;
      spook(r.k, tau, h, r.sigma, r.upsilon, r.a);
      axial_.push_back(r);
      if (t.EI > 0.0) {
        r.k = t.EI * quad_.w[static_cast<std::size_t>(g)] * el.L;
        spook(r.k, tau, h, r.sigma, r.upsilon, r.a);
        for (int c = 0; c < 3; ++c) bending_.push_back(r);
      }
    }
  }
  bed_.clear();
  slope_.clear();
  points_.clear();
  if (bed.present) {
    // Contact points: every node and spec_.contact_points − 1 points inside each element, each
    // with its share of the bed (tributary length times the diameter, at least a millimetre
    // so that a bare wire still has a finite contact stiffness).
    const double tau = bed.damping > 0.0 ? bed.damping / bed.stiffness : relax;
    const int P = std::max(1, spec_.contact_points);
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      const Element& el = elements_[e];
      const double dia = std::max(types_[static_cast<std::size_t>(el.type)].diameter, 1e-3);
      const int last = e + 1 == elements_.size() ? P : P - 1;
      for (int k = 0; k <= last; ++k) {
        ContactPoint c;
        c.offset = el.first;
        c.xi = static_cast<double>(k) / P;
        c.node = k == 0 ? static_cast<int>(e) : (k == P ? static_cast<int>(e) + 1 : -1);
        c.arc = arc_[e] + c.xi * el.L;
        double ell = el.L / P;
        if (c.node >= 0) ell = node_length_[static_cast<std::size_t>(c.node)] / P;
        const double k_bed = bed.stiffness * dia * ell;
        Row r;
        r.offset = el.first;
        r.k = k_bed;
        r.grad = ancf::spread(ancf::shape(c.xi, el.L), bed.normal);
        spook(r.k, tau, h, r.sigma, r.upsilon, r.a);
        // The nodes' slope rows: n·r′ = 0 while in contact, k = k_bed d ℓ³ / 12 over the
        // node's whole tributary length ℓ.
        if (c.node >= 0) {
          const double ln = node_length_[static_cast<std::size_t>(c.node)];
          Row sr;
          sr.offset = 6 * c.node + 3;
          sr.width = 3;
          sr.k = bed.stiffness * dia * ln * ln * ln / 12.0;
          sr.grad.head<3>() = bed.normal;
          spook(sr.k, tau, h, sr.sigma, sr.upsilon, sr.a);
          c.slope = static_cast<int>(slope_.size());
          slope_.push_back(sr);
        }
        // A point whose coordinates are all prescribed (a pinned anchor, a ground fairlead)
        // is held by its prescription, not by the bed.
        c.held = (c.node == 0 && !spec_.anchor_free) || (c.node == nn - 1 && !attached_ && !spec_.fairlead_free);
        const double gap = bed.normal.dot(ancf::combine(ancf::shape(c.xi, el.L), q_.data() + el.first) - bed.point);
        c.active = !c.held && gap <= kContactStartGap;
        points_.push_back(c);
        bed_.push_back(r);
      }
    }
  }
  for (std::vector<Row>* rows : {&axial_, &bending_, &bed_, &slope_})
    for (Row& r : *rows) r.inv_sigma = 1.0 / r.sigma;
  // Prescribed coordinates: the anchor's position; a ground fairlead's position.
  if (attached_ && spec_.fairlead_free)
    throw std::invalid_argument(fmt::format("line '{}': a free fairlead end cannot be on a body", name()));
  fixed_.clear();
  if (!spec_.anchor_free)
    for (int k = 0; k < (spec_.anchor_clamped ? 6 : 3); ++k) fixed_.push_back(k);
  if (!attached_ && !spec_.fairlead_free)
    for (int k = 0; k < 3; ++k) fixed_.push_back(6 * (nn - 1) + k);
  fixed_value_.setZero(static_cast<Eigen::Index>(fixed_.size()));
  fixed_rows_.setZero(n, static_cast<Eigen::Index>(fixed_.size()));
  A_.resize(n);
  rhs_.setZero(n);
  dv_.setZero(n);
  rhs_before_.setZero(n);
  vstar_.setZero(n);
  vplus_.setZero(n);
  scratch_.setZero(n);
  double dr = 0.0, ur = 0.0, ar = 0.0;
  spook(1.0, relax, h, dr, ur, ar);
  relax_upsilon_ = ur;
  relax_a_ = ar;
  out_.element_tension.assign(elements_.size(), 0.0);
}

void MooringLine::assemble(double h, double t_next, bool with_ends) {
  const int n = static_cast<int>(q_.size());
  const int nn = n / 6;
  // Mass (constant part), its momentum, gravity; then element by element a local 12 × 12
  // block and right-hand side: added mass and drag, the axial, bending and geometric terms,
  // the seabed rows of the element's contact points, friction.
  A_ = mass_;
  if (settle_alpha_ > 0.0) A_.scale(1.0 + h * settle_alpha_);  // the settle's damping α M v⁺
  mass_.multiply(v_.data(), rhs_.data());
  Eigen::VectorXd& rhs = rhs_;
  rhs += h * f_grav_;
  const Seabed& bed = spec_.seabed;
  ancf::Mat12 K;
  ancf::Vec12 b;
  using Mat3 = Eigen::Matrix3d;
  // K_ac += P_ac B for the lower 3 × 3 blocks (c ≤ a) of the element's 4 node vectors: every
  // term of the element's block is a scalar pattern over the Hermite weights times a 3 × 3
  // matrix (the rows' gradients are w ⊗ u), and only the lower triangle is read
  // (BlockTridiagonalSpd::add_lower_block).
  auto add_blocks = [&](const ancf::Weights& w, double scale, const Mat3& B) {
    for (int a = 0; a < 4; ++a) {
      const double wa = scale * w[static_cast<std::size_t>(a)];
      for (int c = 0; c <= a; ++c) K.block<3, 3>(3 * a, 3 * c) += (wa * w[static_cast<std::size_t>(c)]) * B;
    }
  };
  // A compliant row of gradient w ⊗ u (gv = its ġ now): its right-hand side r = −a g + Υ ġ −
  // δ/h, b += Σ⁻¹ r (w ⊗ u); returns Σ⁻¹ for its block Σ⁻¹ (w wᵀ) ⊗ (u uᵀ).
  auto kron_row = [&](Row& row, double gv, double defect, const ancf::Weights& w, const Vec3& u) {
    row.rhs = -row.a * row.g + row.upsilon * gv - defect / h;
    const double inv = row.inv_sigma;
    for (int a = 0; a < 4; ++a) b.segment<3>(3 * a) += (inv * row.rhs * w[static_cast<std::size_t>(a)]) * u;
    return inv;
  };
  // A general compliant row into the local block: K += gᵀ Σ⁻¹ g, b += gᵀ Σ⁻¹ r; `local` is
  // the row's first coordinate within the element.
  auto add_row = [&](Row& row, double defect, int local) {
    const double gv = row.grad.head(row.width).dot(v_.segment(row.offset, row.width));
    row.rhs = -row.a * row.g + row.upsilon * gv - defect / h;
    const double inv = row.inv_sigma;
    if (row.width == 12) {
      K.noalias() += (inv * row.grad) * row.grad.transpose();
      b += (inv * row.rhs) * row.grad;
    } else {
      const Vec3 g3 = row.grad.head<3>();
      K.block<3, 3>(local, local).noalias() += (inv * g3) * g3.transpose();
      b.segment<3>(local) += (inv * row.rhs) * g3;
    }
  };
  const Mat3 nnT = bed.normal * bed.normal.transpose();
  std::size_t ia = 0, ib = 0, ip = 0;
  ancf::Vec12 e_pred;
  Eigen::Matrix<double, 3, 12> jac, jac_pred;
  for (const Element& el : elements_) {
    const LineType& t = types_[static_cast<std::size_t>(el.type)];
    const double* e = q_.data() + el.first;
    const double* ev = v_.data() + el.first;
    K.setZero();
    b.setZero();
    const bool added = t.Ca > 0.0 || t.Ca_axial > 0.0;
    const bool drag = t.Cd > 0.0 || t.Cd_axial > 0.0;
    const double area = 0.25 * kPi * t.diameter * t.diameter;
    const bool bend = t.EI > 0.0;
    if (bend) e_pred = q_.segment<12>(el.first) + h * v_.segment<12>(el.first);
    // The implicit share θ of the tension's transverse (geometric) stiffness: none while the
    // element's highest transverse mode, ω² = c_max T / (μ ℓ²), is resolved (h²ω² ≤ 2),
    // rising to ½ (stable at any h) beyond: θ = max(0, ½ − 1/(h²ω²)). Symplectic Euler with
    // an implicit share θ is stable for h²ω² (1 − 2θ) ≤ 4; this keeps a factor 2.
    double theta = 0.0;
    if (spec_.geometric_stiffness) {
      double pull = 0.0;
      for (int g = 0; g < quad_.n; ++g) pull += std::max(-axial_[ia + static_cast<std::size_t>(g)].lambda, 0.0);
      const double T = pull / el.L;
      const double a = h * h * transverse_eigen_ * T / (t.mass_per_length * el.L * el.L);
      theta = a > 2.0 ? 0.5 - 1.0 / a : 0.0;
    }
    Eigen::Matrix4d P_I = Eigen::Matrix4d::Zero();
    for (int g = 0; g < quad_.n; ++g) {
      const double xi = quad_.xi[static_cast<std::size_t>(g)], wl = quad_.w[static_cast<std::size_t>(g)] * el.L;
      const ancf::Weights d1 = ancf::shape_d1(xi, el.L);
      const Vec3 rp = ancf::combine(d1, e), vp = ancf::combine(d1, ev);
      // The point's block terms are all s_I I + s_R r′r′ᵀ (t tᵀ = r′r′ᵀ/|r′|²): per pair (a, c)
      // the scalars go into the patterns P_I (summed over the points, added at the end) and
      // s_R (this point's r′r′ᵀ).
      double rI = 0.0, rR = 0.0;  // added mass and drag: rI I + rR r′r′ᵀ per length
      ancf::Weights sh{};
      const double rp2 = rp.squaredNorm();
      // Added mass and drag: (M_a + h C) on v⁺, M_a v + h C u_c on the right (added-mass
      // momentum, the current's drag), with the weights h_a h_c w_q L; with t = r′/|r′|,
      // M_a = ρ A (Ca (I − t tᵀ) + Ca_axial t tᵀ), C = c_n (I − t tᵀ) + c_t t tᵀ.
      if (added || drag) {
        sh = ancf::shape(xi, el.L);
        const Vec3 rdot = ancf::combine(sh, ev);
        const Vec3 tt = rp / std::sqrt(rp2);
        Vec3 f = Vec3::Zero();
        if (added) {
          const double ma_n = spec_.rho * area * t.Ca, ma_t = spec_.rho * area * t.Ca_axial;
          rI += ma_n;
          rR += (ma_t - ma_n) / rp2;
          f += ma_n * rdot + ((ma_t - ma_n) * tt.dot(rdot)) * tt;
        }
        if (drag) {
          const Vec3 uc = spec_.current.at(ancf::combine(sh, e).z());
          const Vec3 u = uc - rdot;
          const Vec3 u_t = tt.dot(u) * tt, u_n = u - u_t;
          const double c_n = 0.5 * spec_.rho * t.diameter * t.Cd * u_n.norm();
          const double c_t = 0.5 * spec_.rho * kPi * t.diameter * t.Cd_axial * u_t.norm();  // secant damping per length
          rI += h * c_n;
          rR += h * (c_t - c_n) / rp2;
          f += h * (c_n * uc + ((c_t - c_n) * tt.dot(uc)) * tt);
        }
        for (int a = 0; a < 4; ++a) b.segment<3>(3 * a) += (wl * sh[static_cast<std::size_t>(a)]) * f;
      }
      // The axial row ε = ½(r′·r′ − 1), gradient h′ ⊗ r′, ġ = r′·v′; ε is quadratic: the
      // defect δ = ½ h² |v′|². Its geometric stiffness θ h² |λ| ∂²ε/∂e², ∂²ε/∂e² = S′ᵀ S′
      // (block (a, c) = h′_a h′_c I₃).
      Row& row = axial_[ia++];
      row.g = 0.5 * (rp2 - 1.0);
      row.stretch = std::sqrt(rp2);
      row.grad = ancf::spread(d1, rp);
      const double inv = kron_row(row, rp.dot(vp), 0.5 * h * h * vp.squaredNorm(), d1, rp);
      const double geo = theta > 0.0 && row.lambda < 0.0 ? -theta * h * h * row.lambda : 0.0;
      const Mat3 R = rp * rp.transpose();
      for (int a = 0; a < 4; ++a) {
        const double sa = wl * sh[static_cast<std::size_t>(a)], da = d1[static_cast<std::size_t>(a)];
        for (int c = 0; c <= a; ++c) {
          const double ss = sa * sh[static_cast<std::size_t>(c)], dd = da * d1[static_cast<std::size_t>(c)];
          P_I(a, c) += ss * rI + dd * geo;
          K.block<3, 3>(3 * a, 3 * c) += (ss * rR + dd * inv) * R;
        }
      }
      if (bend) {
        const ancf::Weights d2 = ancf::shape_d2(xi, el.L);
        const Vec3 kappa = ancf::curvature(d1, d2, e, jac);
        const Vec3 kappa_pred = ancf::curvature(d1, d2, e_pred.data(), jac_pred);
        const Vec3 jv = jac * v_.segment<12>(el.first);
        for (int c = 0; c < 3; ++c) {
          Row& br = bending_[ib++];
          br.g = kappa[c];
          br.grad = jac.row(c).transpose();
          add_row(br, kappa_pred[c] - kappa[c] - h * jv[c], 0);
        }
      }
    }
    // Seabed rows of the element's contact points in contact (gradient h(ξ) ⊗ n: their blocks
    // summed as one pattern times n nᵀ), the slope rows of its nodes in contact, and friction
    // (with the last step's normal force).
    Eigen::Matrix4d P_bed = Eigen::Matrix4d::Zero();
    bool any_bed = false;
    for (; ip < points_.size() && points_[ip].offset == el.first; ++ip) {
      ContactPoint& c = points_[ip];
      if (!c.active) continue;
      const ancf::Weights sh = ancf::shape(c.xi, el.L);
      Row& nr = bed_[ip];
      nr.g = bed.normal.dot(ancf::combine(sh, e) - bed.point);
      const double inv = kron_row(nr, bed.normal.dot(ancf::combine(sh, ev)), 0.0, sh, bed.normal);
      for (int a = 0; a < 4; ++a)
        for (int cc = 0; cc <= a; ++cc) P_bed(a, cc) += inv * sh[static_cast<std::size_t>(a)] * sh[static_cast<std::size_t>(cc)];
      any_bed = true;
      if (c.slope >= 0) {
        Row& sr = slope_[static_cast<std::size_t>(c.slope)];
        sr.g = bed.normal.dot(Vec3(q_.segment<3>(sr.offset)));
        add_row(sr, 0.0, sr.offset - el.first);
      }
      if (bed.friction > 0.0 && c.force > 0.0) {
        const Mat3 P = Mat3::Identity() - nnT;
        const Vec3 vt = P * ancf::combine(sh, ev);
        Vec3 ta = P * ancf::combine(ancf::shape_d1(c.xi, el.L), e);
        ta = ta.norm() > 0.0 ? Vec3(ta.normalized()) : mbd::any_perpendicular(bed.normal);
        const Vec3 tl = bed.normal.cross(ta);
        const double mu_a = std::isnan(bed.friction_axial) ? bed.friction : bed.friction_axial;
        const double sc = c.force / std::max(vt.norm(), bed.slip_speed);
        add_blocks(sh, 1.0, h * sc * (mu_a * ta * ta.transpose() + bed.friction * tl * tl.transpose()));
      }
    }
    for (int a = 0; a < 4; ++a)
      for (int cc = 0; cc <= a; ++cc) {
        if (any_bed) K.block<3, 3>(3 * a, 3 * cc) += P_bed(a, cc) * nnT;
        K.block<3, 3>(3 * a, 3 * cc).diagonal().array() += P_I(a, cc);
      }
    A_.add_lower_block(el.first, K);
    rhs.segment<12>(el.first) += b;
  }
  // Prescribed coordinates (anchor, ground fairlead; with_ends: also the attached fairlead,
  // for the static settle). Their columns and right-hand sides are kept for the reactions.
  rhs_before_ = rhs;
  const Vec3 target = fairlead_target(t_next);
  for (std::size_t k = 0; k < fixed_.size(); ++k) {
    const int i = fixed_[k];
    double vi = 0.0;
    if (i >= 6) vi = (target[i % 6] - q_[i]) / h;  // the ground fairlead lands on its target
    fixed_value_[static_cast<Eigen::Index>(k)] = vi;
    A_.column(i, fixed_rows_.col(static_cast<Eigen::Index>(k)).data());
  }
  for (std::size_t k = 0; k < fixed_.size(); ++k) A_.prescribe(fixed_[k], fixed_value_[static_cast<Eigen::Index>(k)], rhs.data());
  if (attached_ && with_ends)
    for (int k = 0; k < 3; ++k) A_.prescribe(6 * (nn - 1) + k, 0.0, rhs.data());
}

void MooringLine::apply_fairlead_impulse() {
  // v⁺ = v* − M̃⁻¹ Pᵀ (U μ): the impulse acts on the last node's position only, so its solve
  // has a one-block forward sweep (BlockTridiagonalSpd::solve_last).
  vplus_ = vstar_;
  if (!attached_) return;
  BlockTridiagonalSpd::Vec6 b = BlockTridiagonalSpd::Vec6::Zero();
  b.head<3>() = U_ * mu_;
  A_.solve_last(b, dv_.data());
  vplus_ -= dv_;
}

void MooringLine::solve_free(double h, double t_next) {
  for (int pass = 0;; ++pass) {
    assemble(h, t_next, false);
    if (!A_.factorize())
      throw std::runtime_error(fmt::format("line '{}': the step matrix is not positive definite", name()));
    A_.solve(rhs_.data(), 1);
    vstar_ = rhs_;
    apply_fairlead_impulse();  // the last step's impulse as the estimate
    out_.contact_passes = pass + 1;
    if (!update_contacts(pass < kEngagePasses)) break;
    if (pass + 1 >= spec_.max_contact_passes) {
      ++out_.contact_failures;
      break;
    }
  }
}

bool MooringLine::update_contacts(bool engage) {
  // Release a contact whose normal impulse would pull; engage a free point whose row would
  // push (its residual asks for a positive multiplier), from the velocities vplus_. After
  // kEngagePasses passes only releases: the set then shrinks monotonically and settles.
  if (!spec_.seabed.present) return false;
  const Seabed& bed = spec_.seabed;
  bool changed = false;
  for (std::size_t p = 0; p < points_.size(); ++p) {
    ContactPoint& c = points_[p];
    if (c.held) continue;
    Row& nr = bed_[p];
    const double gv_plus = nr.grad.dot(vplus_.segment<12>(nr.offset));
    if (c.active) {
      if ((nr.rhs - gv_plus) / nr.sigma < 0.0) {
        c.active = false;
        c.force = 0.0;
        changed = true;
      }
    } else if (engage) {
      const double L = elements_[static_cast<std::size_t>(c.offset / 6)].L;
      nr.g = bed.normal.dot(ancf::combine(ancf::shape(c.xi, L), q_.data() + c.offset) - bed.point);
      const double rhs = -nr.a * nr.g + nr.upsilon * nr.grad.dot(v_.segment<12>(nr.offset));
      if (rhs - gv_plus > 0.0) {
        c.active = true;
        changed = true;
      }
    }
  }
  return changed;
}

void MooringLine::add_forces(const mbd::ForceState& s, mbd::GeneralizedForce& /*f*/) {
  // The line's free step (no fairlead impulse yet); an attached fairlead gets its rows'
  // compliance and bias from it (row_step_terms).
  solve_free(h_, s.time() + h_);
  if (!attached_) return;
  const int nn = node_count();
  // The compliance P M̃⁻¹ Pᵀ: the fairlead node's position block of M̃⁻¹.
  const Eigen::Matrix3d C = A_.inverse_last_block().topLeftCorner<3, 3>();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(0.5 * (C + C.transpose()));
  U_ = eig.eigenvectors();
  c_ = eig.eigenvalues().cwiseMax(0.0);
  const Vec3 vN_star = vstar_.segment<3>(6 * (nn - 1)), vN = v_.segment<3>(6 * (nn - 1));
  bias_ = U_.transpose() * (vN_star - relax_upsilon_ * vN);
}

mbd::CompliantRow MooringLine::row(int /*i*/) const {
  mbd::CompliantRow r;
  r.body1 = spec_.fairlead.body;
  r.body2 = mbd::kGround;
  r.stiffness = std::numeric_limits<double>::infinity();
  r.relaxation_time = spec_.relaxation_steps * h_;
  return r;
}

void MooringLine::evaluate_row(int i, const mbd::ForceState& s, mbd::RowKinematics& row) const {
  const int nn = node_count();
  const mbd::Pose& P = s.pose(spec_.fairlead.body);
  const Vec3 arm = P.R * fairlead_B_;
  const Vec3 x = P.c + arm;
  const Vec3 u = U_.col(i);
  row.g = u.dot(x - Vec3(q_.segment<3>(6 * (nn - 1))));
  row.j1.head<3>() = u;
  row.j1.tail<3>() = arm.cross(u);
  row.j2.setZero();
}

void MooringLine::row_step_terms(int i, double& extra_compliance, double& velocity_bias) const {
  extra_compliance = c_[i];
  velocity_bias = bias_[i];
}

void MooringLine::set_row_multiplier(int i, double lambda) { mu_[i] = lambda * h_; }

void MooringLine::advance(const mbd::ForceState& s, double h) {
  if (attached_) {
    apply_fairlead_impulse();
    // The fairlead impulse may have changed the contacts: redo the line's part with it.
    for (int pass = 0; pass < spec_.max_contact_passes && update_contacts(pass < kEngagePasses); ++pass) {
      assemble(h, s.time(), false);
      if (!A_.factorize())
        throw std::runtime_error(fmt::format("line '{}': the step matrix is not positive definite", name()));
      A_.solve(rhs_.data(), 1);
      vstar_ = rhs_;
      apply_fairlead_impulse();
    }
  }
  finish_step(h, /*rows_solved=*/true);
}

void MooringLine::finish_step(double h, bool rows_solved) {
  // Row multipliers hλ = Σ⁻¹ (r − G v⁺): tensions and contact forces.
  std::size_t ia = 0;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    double T = 0.0;
    for (int g = 0; g < quad_.n; ++g) {
      Row& row = axial_[ia++];
      row.mu = (row.rhs - row.grad.dot(vplus_.segment<12>(row.offset))) / row.sigma;
      row.lambda = row.mu / h;
      // The row's force −λ = k ε acts on ε; the axial force is EA ε |r′| (dW/d|r′| of
      // W = ½ EA ε², ε = ½(|r′|² − 1)).
      T += -row.mu / (h * row.k) * types_[static_cast<std::size_t>(elements_[e].type)].EA * row.stretch;
    }
    out_.element_tension[e] = T / quad_.n;
  }
  out_.grounded_nodes = 0;
  out_.grounded_length = 0.0;
  out_.bed_force = 0.0;
  for (std::size_t p = 0; p < points_.size(); ++p) {
    ContactPoint& c = points_[p];
    if (!c.active) continue;
    Row& nr = bed_[p];
    nr.mu = (nr.rhs - nr.grad.dot(vplus_.segment<12>(nr.offset))) / nr.sigma;
    c.force = std::max(nr.mu / h, 0.0);
    out_.bed_force += c.force;
    if (c.node >= 0) ++out_.grounded_nodes;
    if (p > 0 && (points_[p - 1].active || points_[p - 1].held)) out_.grounded_length += c.arc - points_[p - 1].arc;
  }
  // Reactions at the prescribed coordinates: (A v⁺ − rhs)/h on the line, so the line pulls
  // its anchor (and a ground fairlead) with the opposite.
  out_.anchor_force.setZero();
  if (!attached_ || !rows_solved) out_.fairlead_force.setZero();
  for (std::size_t k = 0; k < fixed_.size(); ++k) {
    const int i = fixed_[k];
    const double R = (fixed_rows_.col(static_cast<Eigen::Index>(k)).dot(vplus_) - rhs_before_[i]) / h;
    if (i < 3)
      out_.anchor_force[i] = -R;
    else if (i >= 6)
      out_.fairlead_force[i % 6] = -R;
  }
  if (attached_ && rows_solved) out_.fairlead_force = U_ * mu_ / h;
  magnitude_ = out_.fairlead_force.norm();
  out_.touchdown = touchdown();
  q_ += h * vplus_;
  v_ = vplus_;
}

double MooringLine::elastic_energy(const Eigen::VectorXd& q) const {
  double V = 0.0;
  ancf::Vec12 grad;
  Eigen::Matrix<double, 3, 12> jac;
  std::size_t ia = 0, ib = 0;
  for (const Element& el : elements_) {
    const bool bend = types_[static_cast<std::size_t>(el.type)].EI > 0.0;
    for (int g = 0; g < quad_.n; ++g) {
      const double xi = quad_.xi[static_cast<std::size_t>(g)];
      const ancf::Weights d1 = ancf::shape_d1(xi, el.L);
      const double eps = ancf::axial_strain(d1, q.data() + el.first, grad);
      V += 0.5 * axial_[ia++].k * eps * eps;
      if (bend) {
        const Vec3 kappa = ancf::curvature(d1, ancf::shape_d2(xi, el.L), q.data() + el.first, jac);
        V += 0.5 * bending_[ib].k * kappa.squaredNorm();
        ib += 3;
      }
    }
  }
  const Seabed& bed = spec_.seabed;
  for (std::size_t p = 0; p < points_.size() && bed.present; ++p) {
    const ContactPoint& c = points_[p];
    if (c.held) continue;
    const double L = elements_[static_cast<std::size_t>(c.offset / 6)].L;
    const double gap = bed.normal.dot(ancf::combine(ancf::shape(c.xi, L), q.data() + c.offset) - bed.point);
    if (gap < 0.0) V += 0.5 * bed_[p].k * gap * gap;
    if (c.active && c.slope >= 0) {
      const Row& sr = slope_[static_cast<std::size_t>(c.slope)];
      const double sl = bed.normal.dot(Vec3(q.segment<3>(sr.offset)));
      V += 0.5 * sr.k * sl * sl;
    }
  }
  return V;
}

double MooringLine::gravity_energy(const Eigen::VectorXd& q) const { return -f_grav_.dot(q); }

double MooringLine::potential_energy(const mbd::ForceState& /*s*/) const { return elastic_energy(q_) + gravity_energy(q_); }

double MooringLine::kinetic_energy() const {
  mass_.multiply(v_.data(), scratch_.data());
  return 0.5 * v_.dot(scratch_);
}

double MooringLine::conservative_power(const mbd::ForceState& /*s*/) const {
  // −dV/dt = −Σ k g ġ + f_g·v over the elastic rows, plus gravity.
  double P = f_grav_.dot(v_);
  ancf::Vec12 grad;
  std::size_t ia = 0;
  for (const Element& el : elements_)
    for (int g = 0; g < quad_.n; ++g) {
      const ancf::Weights d1 = ancf::shape_d1(quad_.xi[static_cast<std::size_t>(g)], el.L);
      const double eps = ancf::axial_strain(d1, q_.data() + el.first, grad);
      P -= axial_[ia++].k * eps * grad.dot(v_.segment<12>(el.first));
    }
  return P;
}

double MooringLine::non_conservative_power(const mbd::ForceState& /*s*/) const {
  // Drag on the relative velocity; the rows' damping is in the multipliers (not split here).
  double P = 0.0;
  for (const Element& el : elements_) {
    const LineType& t = types_[static_cast<std::size_t>(el.type)];
    if (t.Cd <= 0.0 && t.Cd_axial <= 0.0) continue;
    for (int g = 0; g < quad_.n; ++g) {
      const double xi = quad_.xi[static_cast<std::size_t>(g)], wl = quad_.w[static_cast<std::size_t>(g)] * el.L;
      const ancf::Weights s = ancf::shape(xi, el.L), d1 = ancf::shape_d1(xi, el.L);
      const Vec3 r = ancf::combine(s, q_.data() + el.first), tt = ancf::combine(d1, q_.data() + el.first).normalized();
      const Vec3 rdot = ancf::combine(s, v_.data() + el.first);
      const Vec3 u = spec_.current.at(r.z()) - rdot;
      const Vec3 u_t = tt * tt.dot(u), u_n = u - u_t;
      const Vec3 F = 0.5 * spec_.rho * t.diameter * (t.Cd * u_n.norm() * u_n + kPi * t.Cd_axial * u_t.norm() * u_t);
      P += wl * F.dot(rdot);
    }
  }
  return P;
}

Vec3 MooringLine::position_at(double s) const {
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const std::size_t e = std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - arc_.begin() - 1, 0)),
                                               elements_.size() - 1);
  const Element& el = elements_[e];
  const double xi = std::clamp((s - arc_[e]) / el.L, 0.0, 1.0);
  return ancf::combine(ancf::shape(xi, el.L), q_.data() + el.first);
}

double MooringLine::height_above_bed(double s) const {
  return spec_.seabed.normal.dot(position_at(s) - spec_.seabed.point);
}

std::vector<MooringLine::Contact> MooringLine::contacts() const {
  std::vector<Contact> out;
  for (std::size_t p = 0; p < points_.size(); ++p) {
    const ContactPoint& c = points_[p];
    out.push_back({c.arc, c.active, c.force, bed_[p].k, height_above_bed(c.arc), c.node});
  }
  return out;
}

double MooringLine::touchdown_geometric() const {
  if (!spec_.seabed.present) return kNaN;
  // The last element (from the fairlead back) with a point at or below the bed, sampled
  // finely; then bisection between that sample and the next one above.
  constexpr int kSamples = 64;
  for (std::size_t e = elements_.size(); e-- > 0;) {
    const double s0 = arc_[e], L = elements_[e].L;
    for (int k = kSamples; k >= 0; --k) {
      const double s = s0 + L * k / kSamples;
      if (height_above_bed(s) > 0.0) continue;
      if (k == kSamples && e + 1 == elements_.size()) return s;
      double lo = s, hi = s + L / kSamples;
      while (hi - lo > 1e-6 * L) {
        const double mid = 0.5 * (lo + hi);
        (height_above_bed(mid) > 0.0 ? hi : lo) = mid;
      }
      return lo;
    }
  }
  return kNaN;
}

double MooringLine::touchdown() const {
  const Seabed& bed = spec_.seabed;
  if (!bed.present) return kNaN;
  // The bed's normal force plus the anchor's normal reaction (the anchor carries its node's
  // share) is the weight of the grounded part: walk from the anchor until the submerged
  // weight reaches it. An anchor off the bed: the geometric estimate.
  if (bed.normal.dot(spec_.anchor - bed.point) > 1e-6 * spec_.length()) return touchdown_geometric();
  const double N = out_.bed_force + (spec_.anchor_free ? 0.0 : -out_.anchor_force.dot(bed.normal));
  if (!(N > 0.0)) return kNaN;
  double cum = 0.0;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    for (const Clump& c : spec_.clumps)
      if (c.node == static_cast<int>(e)) cum += c.submerged_weight;
    const LineType& t = types_[static_cast<std::size_t>(elements_[e].type)];
    const double w = submerged_weight(t, spec_.rho, spec_.g);
    if (cum + w * elements_[e].L >= N && w > 0.0) return arc_[e] + (N - cum) / w;
    cum += w * elements_[e].L;
  }
  return spec_.length();
}

void MooringLine::set_coordinates(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  if (q.size() != q_.size() || v.size() != v_.size())
    throw std::invalid_argument(fmt::format("line '{}': {} coordinates given (expected {})", name(), q.size(), q_.size()));
  q_ = q;
  v_ = v;
}

double MooringLine::settle(double h, double max_time, double speed_tolerance) {
  // Mass-proportional damping α M at about the line's pendulum frequency √(g / L), implicit.
  settle_alpha_ = 2.0 * std::sqrt(spec_.g / std::max(spec_.length(), 1e-3));
  const double h_saved = h_;
  h_ = h;
  double t = 0.0, quiet = 0.0;
  const int nn = node_count();
  while (t < max_time) {
    for (int pass = 0; pass < spec_.max_contact_passes; ++pass) {
      assemble(h, 0.0, true);  // the ends held where they were at t = 0
      if (!A_.factorize())
        throw std::runtime_error(fmt::format("line '{}': the settle matrix is not positive definite", name()));
      A_.solve(rhs_.data(), 1);
      vstar_ = rhs_;
      vplus_ = vstar_;
      if (!update_contacts(pass < kEngagePasses)) break;
    }
    if (attached_) vplus_.segment<3>(6 * (nn - 1)).setZero();
    finish_step(h, /*rows_solved=*/false);  // a held body fairlead: no row impulses to report
    t += h;
    double vmax = 0.0;
    for (int i = 0; i < nn; ++i) vmax = std::max(vmax, v_.segment<3>(6 * i).norm());
    // Settled when the speeds have stayed below the tolerance for the damping's time 1/α, not
    // at one step: an oscillation passing its turning point is slow for a step or two.
    quiet = vmax < speed_tolerance ? quiet + h : 0.0;
    if (quiet >= 1.0 / settle_alpha_) break;
  }
  v_.setZero();
  h_ = h_saved;
  settle_alpha_ = 0.0;
  return t;
}

void MooringLine::save_state(std::vector<double>& out) const {
  Force::save_state(out);
  const double sizes[2] = {static_cast<double>(q_.size()), static_cast<double>(points_.size())};
  put_state(out, sizes, 2);
  put_state(out, q_.data(), static_cast<std::size_t>(q_.size()));
  put_state(out, v_.data(), static_cast<std::size_t>(v_.size()));
  for (const ContactPoint& c : points_) {
    out.push_back(c.active ? 1.0 : 0.0);
    out.push_back(c.force);
  }
  put_state(out, mu_.data(), 3);
  put_state(out, U_.data(), 9);
  for (const Row& r : axial_) out.push_back(r.lambda);
  put_state(out, out_.element_tension.data(), out_.element_tension.size());
  put_state(out, out_.fairlead_force.data(), 3);
  put_state(out, out_.anchor_force.data(), 3);
  out.push_back(static_cast<double>(out_.contact_failures));
}

void MooringLine::load_state(std::span<const double>& in) {
  Force::load_state(in);
  double sizes[2];
  take_state(in, sizes, 2);
  if (sizes[0] != static_cast<double>(q_.size()) || sizes[1] != static_cast<double>(points_.size()))
    throw std::invalid_argument(fmt::format("line '{}': the saved state has {} coordinates (expected {})", name(), sizes[0],
                                            q_.size()));
  take_state(in, q_.data(), static_cast<std::size_t>(q_.size()));
  take_state(in, v_.data(), static_cast<std::size_t>(v_.size()));
  for (ContactPoint& c : points_) {
    c.active = take_state(in) != 0.0;
    c.force = take_state(in);
  }
  take_state(in, mu_.data(), 3);
  take_state(in, U_.data(), 9);
  for (Row& r : axial_) r.lambda = take_state(in);
  take_state(in, out_.element_tension.data(), out_.element_tension.size());
  take_state(in, out_.fairlead_force.data(), 3);
  take_state(in, out_.anchor_force.data(), 3);
  out_.contact_failures = static_cast<long>(take_state(in));
}

}  // namespace abreast::mooring
