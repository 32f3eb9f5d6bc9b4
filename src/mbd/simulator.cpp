// See simulator.hpp. Layout of the velocity vector: body b owns entries 6b..6b+5 =
// [COG velocity (global); angular velocity (global)]. A rigid body carries its world-frame
// angular momentum L, so p = [m v; L] and the gyroscopic term −ω × Iω follows exactly from
// L̇ = τ with ω = I_W(q)⁻¹ L; a coupled block carries p = M v (constant M) and gets the
// gyroscopic term of its rigid inertia explicitly in f (docs/design/THEORY.md §3).
#include "mbd/simulator.hpp"

#include <chrono>
#include <exception>

#include <omp.h>

#include "mbd/forces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/OrderingMethods>
#include <fmt/format.h>

namespace abreast::mbd {

namespace {
// Relative diagonal regularisation of the Schur matrix: keeps the LDLᵀ pivots positive when
// hard rows are redundant (closed loops), at a compliance far below any physical one.
constexpr double kSchurRegularisation = 1e-10;
// A released one-sided row is re-activated when its residual exceeds this share of its
// right-hand side (or of G M⁻¹Gᵀμ): round-off must not make the active set cycle.
constexpr double kActiveSetTolerance = 1e-10;

double dot_row(const Vec6& j, const Eigen::VectorXd& v, const std::vector<int>& adr, int body) {
  return body == kGround ? 0.0 : j.dot(v.segment<6>(adr[static_cast<std::size_t>(body)]));
}
}  // namespace

Simulator::Simulator(Model model, StepOptions options) : model_(std::move(model)), options_(options) {
  model_.validate();
  if (!(options_.time_step > 0.0) || !std::isfinite(options_.time_step))
    throw std::invalid_argument("time step must be positive");
  if (!(options_.relaxation_steps > 0.125))
    throw std::invalid_argument("relaxation_steps must exceed 1/8 (SPOOK stability of hard rows)");
  const auto nb = model_.bodies.size();
  dof_address_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) dof_address_[b] = static_cast<int>(6 * b);
  data_.bodies.resize(nb);
  data_.angular_momentum.resize(nb);
  inertia_inv_B_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const Body& body = model_.bodies[b];
    data_.bodies[b] = {body.position, body.orientation.normalized(), body.velocity, body.angular_velocity};
    inertia_inv_B_[b] = body.inertia.inverse();
    props_.push_back({body.mass, Vec3::Zero(), body.inertia, 0.0, 0.0});
    const Mat3 R = data_.bodies[b].orientation.toRotationMatrix();
    data_.angular_momentum[b] = R * body.inertia * R.transpose() * body.angular_velocity;
  }
  // Mass groups: the coupled blocks, then one group per remaining rigid body.
  body_group_.assign(nb, -1);
  body_local_.assign(nb, 0);
  scheduled_.assign(nb, 0);
  for (const auto& ms : model_.mass_schedules) {
    for (int b : ms->bodies()) scheduled_[static_cast<std::size_t>(b)] = 1;
    schedule_out_.emplace_back(ms->bodies().size());
  }
  for (const MassBlock& blk : model_.mass_blocks) {
    Group g;
    g.bodies = blk.bodies;
    g.coupled = true;
    g.block = static_cast<int>(groups_.size());
    for (int b : blk.bodies) g.scheduled = g.scheduled || scheduled_[static_cast<std::size_t>(b)];
    if (g.scheduled) {
      g.factor = Eigen::LDLT<Eigen::MatrixXd>(blk.matrix.rows());
      g.identity = Eigen::MatrixXd::Identity(blk.matrix.rows(), blk.matrix.cols());
    }
    g.M = blk.matrix;
    g.Minv = blk.matrix.ldlt().solve(Eigen::MatrixXd::Identity(blk.matrix.rows(), blk.matrix.cols()));
    for (std::size_t i = 0; i < g.bodies.size(); ++i) {
      body_group_[static_cast<std::size_t>(g.bodies[i])] = static_cast<int>(groups_.size());
      body_local_[static_cast<std::size_t>(g.bodies[i])] = static_cast<int>(i);
    }
    groups_.push_back(std::move(g));
  }
  for (std::size_t b = 0; b < nb; ++b) {
    if (body_group_[b] >= 0) continue;
    Group g;
    g.bodies = {static_cast<int>(b)};
    g.M = Eigen::MatrixXd::Zero(6, 6);
    g.Minv = Eigen::MatrixXd::Zero(6, 6);
    body_group_[b] = static_cast<int>(groups_.size());
    groups_.push_back(std::move(g));
  }
  for (Group& g : groups_) {
    const auto n = static_cast<Eigen::Index>(6 * g.bodies.size());
    g.p.setZero(n);
    g.rhs.setZero(n);
    g.v.setZero(n);
  }
  pose_k_.resize(nb);
  pose_p_.resize(nb);
  quat_k_.resize(nb);
  quat_p_.resize(nb);
  predicted_.resize(nb);
  scratch_poses_.resize(nb);
  update_poses(data_.bodies, pose_k_);
  for (std::size_t b = 0; b < nb; ++b) quat_k_[b] = data_.bodies[b].orientation;
  for (const Joint& j : model_.joints)
    anchors_.push_back(make_anchors(j, pose_of(pose_k_, j.body1), quat_of(quat_k_, j.body1), pose_of(pose_k_, j.body2),
                                    quat_of(quat_k_, j.body2)));
  for (const ForceElement& fe : model_.forces) data_.elements.push_back(make_force(fe));
  for (const auto& e : model_.elements) data_.elements.push_back(e->clone());
  {
    const ForceState s0(data_.time, pose_k_, data_.bodies);
    for (std::size_t e = 0; e < data_.elements.size(); ++e) data_.elements[e]->setup(s0, options_.time_step);
  }
  sort_elements();
  f_.setZero(nb == 0 ? 0 : dof_address_.back() + 6);
  impulse_.setZero(f_.size());
  vstar_.setZero(f_.size());
  vplus_.setZero(f_.size());
  dv_.setZero(f_.size());
  build_rows();
  build_pattern();
  const std::size_t nr = rows_.size();
  data_.row_gdot.assign(nr, 0.0);
  data_.row_lambda.assign(nr, 0.0);
  data_.row_kin.assign(nr, RowKinematics{});
  data_.step_poses = pose_k_;
  apply_mass_schedules();
}

void Simulator::apply_mass_schedules() {
  // mass_schedule.hpp: the properties at data_.time, then M = M_block + Σ [R(m, c, I) − R(m₀, 0, I₀)].
  if (model_.mass_schedules.empty()) return;
  for (std::size_t k = 0; k < model_.mass_schedules.size(); ++k) {
    const MassSchedule& ms = *model_.mass_schedules[k];
    std::vector<BodyMassProperties>& out = schedule_out_[k];
    ms.evaluate(data_.time, out);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const BodyMassProperties& p = out[i];
      if (!(p.mass > 0) || !std::isfinite(p.mass) || !p.center.allFinite() || !p.inertia.allFinite() ||
          !std::isfinite(p.free_surface_x) || !std::isfinite(p.free_surface_y))
        throw std::runtime_error(fmt::format("mass schedule '{}': body '{}' at t = {} s has mass {} kg (expected finite "
                                             "properties, mass > 0)",
                                             ms.name(), model_.bodies[static_cast<std::size_t>(ms.bodies()[i])].name,
                                             data_.time, p.mass));
      props_[static_cast<std::size_t>(ms.bodies()[i])] = p;
    }
  }
  const auto rigid = [](double m, const Vec3& c, const Mat3& I, Eigen::Ref<Eigen::MatrixXd> out, double sign) {
    const Mat3 S = skew(c);
    out.topLeftCorner<3, 3>() += sign * m * Mat3::Identity();
    out.topRightCorner<3, 3>() -= sign * m * S;
    out.bottomLeftCorner<3, 3>() += sign * m * S;
    out.bottomRightCorner<3, 3>() += sign * (I + m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose()));
  };
  for (Group& g : groups_) {
    if (!g.scheduled) continue;
    g.M = model_.mass_blocks[static_cast<std::size_t>(g.block)].matrix;
    for (std::size_t i = 0; i < g.bodies.size(); ++i) {
      const auto b = static_cast<std::size_t>(g.bodies[i]);
      if (!scheduled_[b]) continue;
      auto blk = g.M.block<6, 6>(static_cast<Eigen::Index>(6 * i), static_cast<Eigen::Index>(6 * i));
      rigid(model_.bodies[b].mass, Vec3::Zero(), model_.bodies[b].inertia, blk, -1.0);
      rigid(props_[b].mass, props_[b].center, props_[b].inertia, blk, 1.0);
    }
    g.factor.compute(g.M);
    if (g.factor.info() != Eigen::Success || !(g.factor.vectorD().minCoeff() > 0))
      throw std::runtime_error(fmt::format("mass schedule: the mass block of body '{}' is not positive definite at t = {} s",
                                           model_.bodies[static_cast<std::size_t>(g.bodies[0])].name, data_.time));
    g.Minv = g.factor.solve(g.identity);
  }
}

void Simulator::save_rows() {
  // No allocation: the vectors were sized at set-up.
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    data_.row_gdot[r] = rows_[r].gdot;
    data_.row_lambda[r] = rows_[r].lambda;
    data_.row_kin[r] = rows_[r].kin;
  }
  std::copy(pose_k_.begin(), pose_k_.end(), data_.step_poses.begin());
}

void Simulator::set_data(const SimulationData& d) {
  const std::size_t nb = data_.bodies.size(), nr = rows_.size(), ne = data_.elements.size();
  if (d.bodies.size() != nb || d.angular_momentum.size() != nb || d.step_poses.size() != nb ||
      d.row_gdot.size() != nr || d.row_lambda.size() != nr || d.row_kin.size() != nr || d.elements.size() != ne)
    throw std::invalid_argument("set_data: the data is of another model (body, row or element counts differ)");
  for (std::size_t e = 0; e < ne; ++e)
    if (d.elements[e]->type() != data_.elements[e]->type() || d.elements[e]->name() != data_.elements[e]->name())
      throw std::invalid_argument("set_data: force element " + std::to_string(e) + " is another element");
  data_ = d;
  for (std::size_t r = 0; r < nr; ++r) {
    rows_[r].gdot = d.row_gdot[r];
    rows_[r].lambda = d.row_lambda[r];
    rows_[r].kin = d.row_kin[r];
  }
  std::copy(d.step_poses.begin(), d.step_poses.end(), pose_k_.begin());
  sort_elements();
  apply_mass_schedules();
}

void Simulator::sort_elements() {
  serial_elements_.clear();
  concurrent_elements_.clear();
  for (std::size_t e = 0; e < data_.elements.size(); ++e)
    (data_.elements[e]->self_contained() ? concurrent_elements_ : serial_elements_).push_back(static_cast<int>(e));
}

template <class Fn>
void Simulator::for_concurrent_elements(const Fn& fn) {
  const int n = static_cast<int>(concurrent_elements_.size());
  if (!options_.concurrent_elements || n < 2 || omp_get_max_threads() < 2 || omp_in_parallel()) {
    for (int e : concurrent_elements_) fn(*data_.elements[static_cast<std::size_t>(e)]);
    return;
  }
  std::exception_ptr error;
  int failed = n;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    try {
      fn(*data_.elements[static_cast<std::size_t>(concurrent_elements_[static_cast<std::size_t>(i)])]);
    } catch (...) {
#pragma omp critical(abreast_simulator_elements)
      if (i < failed) failed = i, error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
}

namespace {
// Tag of the flat form (save_data), so that another vector is not read as one: "abrs" as a
// number (0x61627273) plus the format (2: with the active-set statistics) in thousandths.
constexpr double kDataTag = 1633841779.002;

void put3(std::vector<double>& out, const Vec3& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }

// The flat vector being read: values from the front, with the reason when it ends early.
struct FlatReader {
  std::span<const double> in;
  double next(const char* what) {
    if (in.empty()) throw std::invalid_argument(std::string("load_data: the saved data ends early (at ") + what + ")");
    const double x = in.front();
    in = in.subspan(1);
    return x;
  }
  Vec3 vec3(const char* what) {
    const double x = next(what), y = next(what), z = next(what);
    return {x, y, z};
  }
  void vec(const char* what, double* p, int n) {
    for (int i = 0; i < n; ++i) p[i] = next(what);
  }
  std::size_t count(const char* what, std::size_t expected) {
    const double n = next(what);
    if (n != static_cast<double>(expected))
      throw std::invalid_argument(fmt::format("load_data: the saved data has {} {}, this model {}", n, what, expected));
    return expected;
  }
};
}  // namespace

std::vector<double> save_data(const SimulationData& d) {
  std::vector<double> out;
  out.insert(out.end(), {kDataTag, d.time, static_cast<double>(d.steps), static_cast<double>(d.bodies.size()),
                         static_cast<double>(d.row_gdot.size()), static_cast<double>(d.elements.size())});
  for (std::size_t b = 0; b < d.bodies.size(); ++b) {
    const BodyState& s = d.bodies[b];
    put3(out, s.position);
    out.insert(out.end(), {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()});
    put3(out, s.velocity);
    put3(out, s.angular_velocity);
    put3(out, d.angular_momentum[b]);
  }
  for (std::size_t r = 0; r < d.row_gdot.size(); ++r) {
    out.insert(out.end(), {d.row_gdot[r], d.row_lambda[r], d.row_kin[r].g});
    out.insert(out.end(), d.row_kin[r].j1.data(), d.row_kin[r].j1.data() + 6);
    out.insert(out.end(), d.row_kin[r].j2.data(), d.row_kin[r].j2.data() + 6);
  }
  for (const Pose& p : d.step_poses) {
    put3(out, p.c);
    out.insert(out.end(), p.R.data(), p.R.data() + 9);
  }
  out.insert(out.end(), {static_cast<double>(d.active_set_passes), static_cast<double>(d.active_set_failures)});
  std::vector<double> state;
  for (std::size_t e = 0; e < d.elements.size(); ++e) {
    state.clear();
    d.elements[e]->save_state(state);
    out.push_back(static_cast<double>(state.size()));
    out.insert(out.end(), state.begin(), state.end());
  }
  return out;
}

void load_data(std::span<const double> flat, SimulationData& d) {
  FlatReader r{flat};
  if (r.next("the tag") != kDataTag) throw std::invalid_argument("load_data: not simulator data (saved by save_data)");
  d.time = r.next("time");
  const double steps = r.next("steps");
  if (!(steps >= 0) || steps != std::floor(steps)) throw std::invalid_argument("load_data: steps is not a count");
  d.steps = static_cast<long>(steps);
  const std::size_t nb = r.count("bodies", d.bodies.size());
  const std::size_t nr = r.count("constraint rows", d.row_gdot.size());
  const std::size_t ne = r.count("force elements", d.elements.size());
  for (std::size_t b = 0; b < nb; ++b) {
    BodyState& s = d.bodies[b];
    s.position = r.vec3("a body state");
    const double w = r.next("a body state"), x = r.next("a body state"), y = r.next("a body state"),
                 z = r.next("a body state");
    s.orientation = Quat(w, x, y, z);
    s.velocity = r.vec3("a body state");
    s.angular_velocity = r.vec3("a body state");
    d.angular_momentum[b] = r.vec3("a body state");
  }
  for (std::size_t k = 0; k < nr; ++k) {
    d.row_gdot[k] = r.next("a row");
    d.row_lambda[k] = r.next("a row");
    d.row_kin[k].g = r.next("a row");
    r.vec("a row", d.row_kin[k].j1.data(), 6);
    r.vec("a row", d.row_kin[k].j2.data(), 6);
  }
  for (Pose& p : d.step_poses) {
    p.c = r.vec3("a step pose");
    r.vec("a step pose", p.R.data(), 9);
  }
  d.active_set_passes = static_cast<int>(r.next("the active-set statistics"));
  d.active_set_failures = static_cast<long>(r.next("the active-set statistics"));
  for (std::size_t e = 0; e < ne; ++e) {
    Force& el = *d.elements[e];
    const double n = r.next("an element's state length");
    if (!(n >= 0) || n != std::floor(n) || n > static_cast<double>(r.in.size()))
      throw std::invalid_argument(fmt::format("load_data: force '{}': saved state length {} (with {} values left)",
                                              el.name(), n, r.in.size()));
    std::span<const double> state = r.in.first(static_cast<std::size_t>(n));
    el.load_state(state);
    if (!state.empty())
      throw std::invalid_argument(fmt::format("load_data: force '{}': {} saved state values left over (another element?)",
                                              el.name(), state.size()));
    r.in = r.in.subspan(static_cast<std::size_t>(n));
  }
  if (!r.in.empty())
    throw std::invalid_argument(fmt::format("load_data: {} values after the last element", r.in.size()));
}

const Pose& Simulator::pose_of(const std::vector<Pose>& poses, int b) const {
  return b == kGround ? ground_pose_ : poses[static_cast<std::size_t>(b)];
}
const Quat& Simulator::quat_of(const std::vector<Quat>& quats, int b) const {
  return b == kGround ? ground_quat_ : quats[static_cast<std::size_t>(b)];
}

void Simulator::update_poses(const std::vector<BodyState>& s, std::vector<Pose>& poses) const {
  for (std::size_t b = 0; b < s.size(); ++b) {
    poses[b].c = s[b].position;
    poses[b].R = s[b].orientation.toRotationMatrix();
  }
}

void Simulator::build_rows() {
  const double h = options_.time_step;
  auto spook = [h](Row& row, double k, double tau) {
    const double d = tau / h;
    row.upsilon = 1.0 / (1.0 + 4.0 * d);
    row.a = 4.0 * row.upsilon / h;
    row.sigma = std::isinf(k) ? 0.0 : 4.0 / (h * h * k * (1.0 + 4.0 * d));
  };
  for (std::size_t j = 0; j < model_.joints.size(); ++j) {
    const Joint& joint = model_.joints[j];
    joint_first_row_.push_back(static_cast<int>(rows_.size()));
    const double tau = std::isnan(joint.relaxation_time) ? options_.relaxation_steps * h : joint.relaxation_time;
    for (int i = 0; i < rows_of(joint.type); ++i) {
      Row row;
      row.body[0] = joint.body1;
      row.body[1] = joint.body2;
      row.joint = static_cast<int>(j);
      spook(row, joint.stiffness, tau);
      if (joint.unilateral && joint.type == JointType::point_on_plane) row.lo = 0.0;
      if (joint.unilateral && joint.type == JointType::distance) row.hi = 0.0;
      rows_.push_back(row);
    }
  }
  for (std::size_t f = 0; f < data_.elements.size(); ++f) {
    for (int i = 0; i < data_.elements[f]->row_count(); ++i) {
      const CompliantRow cr = data_.elements[f]->row(i);
      Row row;
      row.body[0] = cr.body1;
      row.body[1] = cr.body2;
      row.force = static_cast<int>(f);
      row.force_row = i;
      spook(row, cr.stiffness, cr.relaxation_time);
      rows_.push_back(row);
    }
  }
  // Slots: the mass groups each row touches, and where its M⁻¹ Gᵀ goes in w_.
  int w_size = 0;
  for (Row& row : rows_) {
    for (int k = 0; k < 2; ++k) {
      if (row.body[k] == kGround) continue;
      const int g = body_group_[static_cast<std::size_t>(row.body[k])];
      if (row.n_slots == 1 && row.slot_group[0] == g) continue;
      row.slot_group[row.n_slots] = g;
      row.slot_w[row.n_slots] = w_size;
      w_size += 6 * static_cast<int>(groups_[static_cast<std::size_t>(g)].bodies.size());
      ++row.n_slots;
    }
  }
  w_.setZero(w_size);
  scratch_rows_.resize(rows_.size());
}

void Simulator::build_pattern() {
  const int n = static_cast<int>(rows_.size());
  b_.setZero(n);
  mu_.setZero(n);
  if (n == 0) return;
  std::vector<std::vector<int>> group_rows(groups_.size());
  for (int r = 0; r < n; ++r)
    for (int t = 0; t < rows_[static_cast<std::size_t>(r)].n_slots; ++t)
      group_rows[static_cast<std::size_t>(rows_[static_cast<std::size_t>(r)].slot_group[t])].push_back(r);
  struct Pair { int r, s; };
  std::vector<Pair> pairs;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const auto& list = group_rows[g];
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = i; j < list.size(); ++j) {
        const int r = list[i], s = list[j];
        pairs.push_back({r, s});
        const Row& R = rows_[static_cast<std::size_t>(r)];
        const Row& Srow = rows_[static_cast<std::size_t>(s)];
        const int t = R.slot_group[0] == static_cast<int>(g) ? 0 : 1;
        for (int k = 0; k < 2; ++k) {
          const int body = Srow.body[k];
          if (body == kGround || body_group_[static_cast<std::size_t>(body)] != static_cast<int>(g)) continue;
          contributions_.push_back({-1, R.slot_w[t] + 6 * body_local_[static_cast<std::size_t>(body)], s, k, r});
        }
      }
  }
  // Fill-reducing ordering of the Schur pattern, once; the rows take permuted positions so
  // that the factorisation itself runs in natural order without copies.
  {
    std::vector<Eigen::Triplet<double, int>> trip;
    for (const Pair& p : pairs) {
      trip.emplace_back(p.r, p.s, 1.0);
      trip.emplace_back(p.s, p.r, 1.0);
    }
    SparseMatrix sym(n, n);
    sym.setFromTriplets(trip.begin(), trip.end());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
    Eigen::AMDOrdering<int> amd;
    amd(sym, pinv);
    const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm = pinv.inverse();
    for (int r = 0; r < n; ++r) rows_[static_cast<std::size_t>(r)].pos = perm.indices()[r];
  }
  std::vector<Eigen::Triplet<double, int>> trip;
  for (const Pair& p : pairs) {
    const int i = rows_[static_cast<std::size_t>(p.r)].pos, j = rows_[static_cast<std::size_t>(p.s)].pos;
    trip.emplace_back(std::min(i, j), std::max(i, j), 0.0);
  }
  S_.resize(n, n);
  S_.setFromTriplets(trip.begin(), trip.end());
  S_.makeCompressed();
  const double* base = S_.valuePtr();
  for (Contribution& c : contributions_) {
    const int i = rows_[static_cast<std::size_t>(c.r)].pos, j = rows_[static_cast<std::size_t>(c.s)].pos;
    c.value = static_cast<int>(&S_.coeffRef(std::min(i, j), std::max(i, j)) - base);
  }
  for (Row& row : rows_) row.diag_value = static_cast<int>(&S_.coeffRef(row.pos, row.pos) - base);
  ldlt_.analyzePattern(S_);
}

ForceState Simulator::current_state() const {
  update_poses(data_.bodies, scratch_poses_);
  return ForceState(data_.time, scratch_poses_, data_.bodies);
}

void Simulator::accumulate_forces() {
  f_.setZero();
  for (std::size_t b = 0; b < data_.bodies.size(); ++b) {
    f_.segment<3>(dof_address_[b]) += props_[b].mass * model_.gravity;
    if (!scheduled_[b]) continue;
    // The weight at the current centre of gravity, and the free-surface shift of the liquids'
    // weight for the rotation (φ, θ) from the initial orientation (mass_schedule.hpp).
    const BodyMassProperties& p = props_[b];
    const Eigen::AngleAxisd turn(data_.bodies[b].orientation * model_.bodies[b].orientation.conjugate());
    const Vec3 rot = turn.angle() * turn.axis();
    const double g = -model_.gravity.z();
    f_.segment<3>(dof_address_[b] + 3) += (pose_k_[b].R * p.center).cross(p.mass * model_.gravity) +
                                          Vec3(g * p.free_surface_x * rot.x(), g * p.free_surface_y * rot.y(), 0.0);
  }
  for (const Group& g : groups_) {
    if (!g.coupled) continue;
    for (int b : g.bodies) {
      const auto bi = static_cast<std::size_t>(b);
      const Mat3& R = pose_k_[bi].R;
      const Vec3& w = data_.bodies[bi].angular_velocity;
      f_.segment<3>(dof_address_[bi] + 3) -= w.cross(R * props_[bi].inertia * R.transpose() * w);
    }
  }
  const ForceState s(data_.time, pose_k_, data_.bodies);
  GeneralizedForce f(f_, pose_k_, dof_address_);
  for (int e : serial_elements_) data_.elements[static_cast<std::size_t>(e)]->add_forces(s, f);
  // The self-contained elements add nothing to f (Force::self_contained): the mooring lines'
  // block steps, concurrently.
  for_concurrent_elements([&](Force& e) { e.add_forces(s, f); });
}

void Simulator::evaluate_rows(const std::vector<Pose>& poses, const std::vector<Quat>& quats, bool predicted) {
  // predicted: only g, into g_pred; otherwise g and G at q_k.
  RowKinematics tmp[6];
  auto store = [predicted](Row& row, const RowKinematics& k) {
    if (predicted) {
      row.g_pred = k.g;
    } else {
      row.kin = k;
    }
  };
  for (std::size_t j = 0; j < model_.joints.size(); ++j) {
    const Joint& joint = model_.joints[j];
    evaluate_joint(joint.type, anchors_[j], pose_of(poses, joint.body1), quat_of(quats, joint.body1),
                   pose_of(poses, joint.body2), quat_of(quats, joint.body2), tmp);
    const int first = joint_first_row_[j];
    for (int i = 0; i < rows_of(joint.type); ++i) store(rows_[static_cast<std::size_t>(first + i)], tmp[i]);
  }
  const ForceState s(data_.time, poses, data_.bodies);
  for (Row& row : rows_) {
    if (row.force < 0) continue;
    data_.elements[static_cast<std::size_t>(row.force)]->evaluate_row(row.force_row, s, tmp[0]);
    store(row, tmp[0]);
  }
}

void Simulator::fill_schur() {
  double* val = S_.valuePtr();
  std::fill(val, val + S_.nonZeros(), 0.0);
  for (const Contribution& c : contributions_) {
    const Row& s = rows_[static_cast<std::size_t>(c.s)];
    if (!s.active || !rows_[static_cast<std::size_t>(c.r)].active) continue;
    val[c.value] += (c.k == 0 ? s.kin.j1 : s.kin.j2).dot(w_.segment<6>(c.w_offset));
  }
  for (Row& row : rows_) {
    double& d = val[row.diag_value];
    d = row.active ? d * (1.0 + kSchurRegularisation) + row.sigma + row.sigma_step : 1.0;
    b_[row.pos] = row.active ? b_[row.pos] : 0.0;
  }
}

void Simulator::step() {
  using Clock = std::chrono::steady_clock;
  Clock::time_point last;
  if (profile_) last = Clock::now();
  const auto lap = [&](double StepProfile::*phase) {
    if (!profile_) return;
    const Clock::time_point now = Clock::now();
    profile_->*phase += std::chrono::duration<double>(now - last).count();
    last = now;
  };
  const double h = options_.time_step;
  const std::size_t nb = data_.bodies.size();
  update_poses(data_.bodies, pose_k_);
  for (std::size_t b = 0; b < nb; ++b) quat_k_[b] = data_.bodies[b].orientation;
  const bool correct = options_.second_order_correction && !rows_.empty();
  if (correct) {
    for (std::size_t b = 0; b < nb; ++b) {
      predicted_[b].position = data_.bodies[b].position + h * data_.bodies[b].velocity;
      predicted_[b].orientation = integrate_rotation(data_.bodies[b].orientation, data_.bodies[b].angular_velocity, h);
      quat_p_[b] = predicted_[b].orientation;
    }
    update_poses(predicted_, pose_p_);
  }
  accumulate_forces();
  // Momentum, M⁻¹ and the unconstrained velocity v* = M⁻¹ (p + h f), group by group.
  for (Group& g : groups_) {
    if (!g.coupled) {
      const auto b = static_cast<std::size_t>(g.bodies[0]);
      const double m = model_.bodies[b].mass;
      const Mat3& R = pose_k_[b].R;
      g.Minv.topLeftCorner<3, 3>() = Mat3::Identity() / m;
      g.Minv.bottomRightCorner<3, 3>() = R * inertia_inv_B_[b] * R.transpose();
      g.p.head<3>() = m * data_.bodies[b].velocity;
      g.p.tail<3>() = data_.angular_momentum[b];
    } else {
      for (std::size_t i = 0; i < g.bodies.size(); ++i) {
        const auto b = static_cast<std::size_t>(g.bodies[i]);
        g.v.segment<3>(static_cast<Eigen::Index>(6 * i)) = data_.bodies[b].velocity;
        g.v.segment<3>(static_cast<Eigen::Index>(6 * i + 3)) = data_.bodies[b].angular_velocity;
      }
      g.p.noalias() = g.M * g.v;
    }
    for (std::size_t i = 0; i < g.bodies.size(); ++i)
      g.rhs.segment<6>(static_cast<Eigen::Index>(6 * i)) = g.p.segment<6>(static_cast<Eigen::Index>(6 * i)) + h * f_.segment<6>(dof_address_[static_cast<std::size_t>(g.bodies[i])]);
    g.v.noalias() = g.Minv * g.rhs;
    for (std::size_t i = 0; i < g.bodies.size(); ++i)
      vstar_.segment<6>(dof_address_[static_cast<std::size_t>(g.bodies[i])]) = g.v.segment<6>(static_cast<Eigen::Index>(6 * i));
  }
  lap(&StepProfile::forces);
  vplus_ = vstar_;
  impulse_.setZero();
  if (!rows_.empty()) {
    evaluate_rows(pose_k_, quat_k_, false);
    if (correct) evaluate_rows(pose_p_, quat_p_, true);
    for (Row& row : rows_) {
      // w = M_g⁻¹ G_gᵀ for each group the row touches.
      for (int t = 0; t < row.n_slots; ++t) {
        const Group& g = groups_[static_cast<std::size_t>(row.slot_group[t])];
        auto w = w_.segment(row.slot_w[t], g.Minv.rows());
        w.setZero();
        for (int k = 0; k < 2; ++k) {
          const int body = row.body[k];
          if (body == kGround || body_group_[static_cast<std::size_t>(body)] != row.slot_group[t]) continue;
          const int loc = body_local_[static_cast<std::size_t>(body)];
          w.noalias() += g.Minv.middleCols<6>(6 * loc) * (k == 0 ? row.kin.j1 : row.kin.j2);
        }
      }
      double gv_k = 0.0, gv_star = 0.0;
      for (int k = 0; k < 2; ++k) {
        const int body = row.body[k];
        if (body == kGround) continue;
        const Vec6& j = k == 0 ? row.kin.j1 : row.kin.j2;
        const BodyState& s = data_.bodies[static_cast<std::size_t>(body)];
        gv_k += j.head<3>().dot(s.velocity) + j.tail<3>().dot(s.angular_velocity);
        gv_star += dot_row(j, vstar_, dof_address_, body);
      }
      // SPOOK: G v⁺ + Σ hλ = −(4/h) Υ g + Υ ġ, moved to the Schur form with v⁺ = v* + M⁻¹Gᵀhλ.
      double rhs = -row.a * row.kin.g;
      if (correct) {
        const double gdot = data_.steps == 0 ? gv_k : 0.5 * (gv_k + row.gdot);
        row.defect = row.g_pred - row.kin.g - h * gv_k;
        rhs += row.upsilon * gdot - row.defect / h;
      } else {
        rhs += row.upsilon * gv_k;
      }
      if (row.force >= 0) {
        double bias = 0.0;
        data_.elements[static_cast<std::size_t>(row.force)]->row_step_terms(row.force_row, row.sigma_step, bias);
        rhs += bias;
      }
      row.active = true;
      row.b0 = rhs - gv_star;
      b_[row.pos] = row.b0;
    }
    lap(&StepProfile::rows);
    // Active set of the one-sided rows: solve; release the rows whose multiplier has the
    // wrong sign; when none does, re-activate a released row whose own equation, with the
    // others' multipliers, now asks for a multiplier of the allowed sign (it would be
    // violated: r_i = b_i − G_i M⁻¹Gᵀμ has the sign of the μ_i it needs, S_ii > 0); repeat
    // until nothing changes (converged) or max_active_set_iterations passes.
    bool converged = false;
    int passes = 0;
    for (int pass = 0; pass < std::max(1, options_.max_active_set_iterations); ++pass) {
      ++passes;
      fill_schur();
      ldlt_.factorize_in_place(S_);
      mu_ = ldlt_.solve(b_);
      if (pass == 0) lap(&StepProfile::solve);
      bool changed = false;
      for (Row& row : rows_) {
        if (!row.active) continue;
        const double mu = mu_[row.pos];
        if (mu < row.lo * h || mu > row.hi * h) {
          row.active = false;
          changed = true;
        }
      }
      if (!changed) {
        // G M⁻¹Gᵀμ of the active rows, through the velocities it gives.
        dv_.setZero();
        add_row_velocities(dv_);
        for (Row& row : rows_) {
          if (row.active || (row.lo == -kInf && row.hi == kInf)) continue;
          const double gdv = dot_row(row.kin.j1, dv_, dof_address_, row.body[0]) + dot_row(row.kin.j2, dv_, dof_address_, row.body[1]);
          const double r = row.b0 - gdv;
          const double tol = kActiveSetTolerance * std::max({std::abs(row.b0), std::abs(gdv), 1e-300});
          if ((row.lo == 0.0 && r > tol) || (row.hi == 0.0 && r < -tol)) {
            row.active = true;
            b_[row.pos] = row.b0;
            changed = true;
          }
        }
      }
      if (!changed) {
        converged = true;
        break;
      }
    }
    data_.active_set_passes = passes;
    if (!converged) ++data_.active_set_failures;
    lap(&StepProfile::active_set);
    if (correct && options_.refine_prediction) refine_prediction(h);
    lap(&StepProfile::refine);
    for (Row& row : rows_) {
      const double mu = row.active ? mu_[row.pos] : 0.0;
      row.lambda = mu / h;
      for (int t = 0; t < row.n_slots; ++t) {
        const Group& g = groups_[static_cast<std::size_t>(row.slot_group[t])];
        for (std::size_t i = 0; i < g.bodies.size(); ++i)
          vplus_.segment<6>(dof_address_[static_cast<std::size_t>(g.bodies[i])]) += mu * w_.segment<6>(row.slot_w[t] + static_cast<int>(6 * i));
      }
      for (int k = 0; k < 2; ++k)
        if (row.body[k] != kGround) impulse_.segment<6>(dof_address_[static_cast<std::size_t>(row.body[k])]) += mu * (k == 0 ? row.kin.j1 : row.kin.j2);
    }
    for (Row& row : rows_) {
      row.gdot = dot_row(row.kin.j1, vplus_, dof_address_, row.body[0]) + dot_row(row.kin.j2, vplus_, dof_address_, row.body[1]);
      if (row.force >= 0) data_.elements[static_cast<std::size_t>(row.force)]->set_row_multiplier(row.force_row, row.lambda);
    }
  }
  integrate(h);
  data_.time += h;
  ++data_.steps;
  save_rows();
  apply_mass_schedules();
  if (data_.elements.size() > 0) {
    const ForceState s = current_state();
    for (int e : serial_elements_) data_.elements[static_cast<std::size_t>(e)]->advance(s, h);
    for_concurrent_elements([&](Force& e) { e.advance(s, h); });
  }
  lap(&StepProfile::finish);
  if (profile_) ++profile_->steps;
}

void Simulator::add_row_velocities(Eigen::VectorXd& v) const {
  for (const Row& row : rows_) {
    if (!row.active) continue;
    const double mu = mu_[row.pos];
    for (int t = 0; t < row.n_slots; ++t) {
      const Group& g = groups_[static_cast<std::size_t>(row.slot_group[t])];
      for (std::size_t i = 0; i < g.bodies.size(); ++i)
        v.segment<6>(dof_address_[static_cast<std::size_t>(g.bodies[i])]) += mu * w_.segment<6>(row.slot_w[t] + static_cast<int>(6 * i));
    }
  }
}

void Simulator::refine_prediction(double h) {
  // Second pass: the curvature defect δ predicted with v⁺ of the first solve instead of
  // v_k (the factorisation is reused; only the right-hand side changes).
  vplus_ = vstar_;
  add_row_velocities(vplus_);
  for (std::size_t b = 0; b < data_.bodies.size(); ++b) {
    const auto i = static_cast<Eigen::Index>(dof_address_[b]);
    predicted_[b].position = data_.bodies[b].position + h * vplus_.segment<3>(i);
    predicted_[b].orientation = integrate_rotation(data_.bodies[b].orientation, vplus_.segment<3>(i + 3), h);
    quat_p_[b] = predicted_[b].orientation;
  }
  update_poses(predicted_, pose_p_);
  evaluate_rows(pose_p_, quat_p_, true);
  for (Row& row : rows_) {
    if (!row.active) continue;
    const double gv = dot_row(row.kin.j1, vplus_, dof_address_, row.body[0]) + dot_row(row.kin.j2, vplus_, dof_address_, row.body[1]);
    const double defect_new = row.g_pred - row.kin.g - h * gv;
    b_[row.pos] += (row.defect - defect_new) / h;
    row.defect = defect_new;
  }
  mu_ = ldlt_.solve(b_);
  vplus_ = vstar_;
}

void Simulator::integrate(double h) {
  for (std::size_t b = 0; b < data_.bodies.size(); ++b) {
    BodyState& s = data_.bodies[b];
    const auto i = static_cast<Eigen::Index>(dof_address_[b]);
    const Vec3 v = vplus_.segment<3>(i), w = vplus_.segment<3>(i + 3);
    s.position += h * v;
    s.orientation = integrate_rotation(s.orientation, w, h);
    s.velocity = v;
    if (groups_[static_cast<std::size_t>(body_group_[b])].coupled) {
      s.angular_velocity = w;
    } else {
      data_.angular_momentum[b] += h * f_.segment<3>(i + 3) + impulse_.segment<3>(i + 3);
      const Mat3 R = s.orientation.toRotationMatrix();
      s.angular_velocity = R * (inertia_inv_B_[b] * (R.transpose() * data_.angular_momentum[b]));
    }
  }
}

Vec3 Simulator::angular_momentum(int b) const {
  const BodyState& s = data_.bodies[static_cast<std::size_t>(b)];
  const Mat3 R = s.orientation.toRotationMatrix();
  return R * props_[static_cast<std::size_t>(b)].inertia * R.transpose() * s.angular_velocity;
}

double Simulator::row_multiplier(int j, int i) const {
  return rows_[static_cast<std::size_t>(joint_first_row_[static_cast<std::size_t>(j)] + i)].lambda;
}

JointLoad Simulator::joint_load(int j) const {
  const Joint& joint = model_.joints[static_cast<std::size_t>(j)];
  const JointAnchors& a = anchors_[static_cast<std::size_t>(j)];
  const int first = joint_first_row_[static_cast<std::size_t>(j)];
  const bool on_body2 = joint.body2 != kGround;
  Vec3 F = Vec3::Zero(), tau = Vec3::Zero();
  for (int i = 0; i < rows_of(joint.type); ++i) {
    const Row& row = rows_[static_cast<std::size_t>(first + i)];
    const Vec6& jac = on_body2 ? row.kin.j2 : row.kin.j1;
    F += jac.head<3>() * row.lambda;
    tau += jac.tail<3>() * row.lambda;
  }
  const Pose& P = pose_of(pose_k_, on_body2 ? joint.body2 : joint.body1);
  JointLoad load;
  load.point = P.c + P.R * (on_body2 ? a.p2_B2 : a.p1_B1);
  const Vec3 M = tau + (P.c - load.point).cross(F);  // about the joint point
  load.force = on_body2 ? F : Vec3(-F);
  load.moment = on_body2 ? M : Vec3(-M);
  return load;
}

double Simulator::kinetic_energy() const {
  double T = 0.0;
  for (const Group& g : groups_) {
    if (g.coupled) {
      Eigen::VectorXd v(g.M.rows());
      for (std::size_t i = 0; i < g.bodies.size(); ++i) {
        const BodyState& s = data_.bodies[static_cast<std::size_t>(g.bodies[i])];
        v.segment<3>(static_cast<Eigen::Index>(6 * i)) = s.velocity;
        v.segment<3>(static_cast<Eigen::Index>(6 * i + 3)) = s.angular_velocity;
      }
      T += 0.5 * v.dot(g.M * v);
    } else {
      const auto b = static_cast<std::size_t>(g.bodies[0]);
      const BodyState& s = data_.bodies[b];
      T += 0.5 * model_.bodies[b].mass * s.velocity.squaredNorm() + 0.5 * s.angular_velocity.dot(data_.angular_momentum[b]);
    }
  }
  for (std::size_t e = 0; e < data_.elements.size(); ++e) T += data_.elements[e]->kinetic_energy();
  return T;
}

double Simulator::potential_energy() const {
  double V = 0.0;
  for (std::size_t b = 0; b < data_.bodies.size(); ++b) {
    Vec3 x = data_.bodies[b].position;
    if (scheduled_[b]) x += data_.bodies[b].orientation * props_[b].center;
    V -= props_[b].mass * model_.gravity.dot(x);
  }
  const ForceState s = current_state();
  for (std::size_t e = 0; e < data_.elements.size(); ++e) V += data_.elements[e]->potential_energy(s);
  return V;
}

double Simulator::element_potential_energy(int f) const {
  return data_.elements[static_cast<std::size_t>(f)]->potential_energy(current_state());
}

double Simulator::element_conservative_power(int f) const {
  return data_.elements[static_cast<std::size_t>(f)]->conservative_power(current_state());
}

bool Simulator::element_body_forces(int f, Eigen::Ref<Eigen::VectorXd> out) const {
  return data_.elements[static_cast<std::size_t>(f)]->body_forces(current_state(), out);
}

double Simulator::element_non_conservative_power(int f) const {
  return data_.elements[static_cast<std::size_t>(f)]->non_conservative_power(current_state());
}

double Simulator::constraint_violation() const {
  update_poses(data_.bodies, scratch_poses_);
  double worst = 0.0;
  RowKinematics tmp[6];
  for (std::size_t j = 0; j < model_.joints.size(); ++j) {
    const Joint& joint = model_.joints[j];
    if (!std::isinf(joint.stiffness)) continue;
    auto q = [this](int b) -> const Quat& { return b == kGround ? ground_quat_ : data_.bodies[static_cast<std::size_t>(b)].orientation; };
    evaluate_joint(joint.type, anchors_[j], pose_of(scratch_poses_, joint.body1), q(joint.body1),
                   pose_of(scratch_poses_, joint.body2), q(joint.body2), tmp);
    for (int i = 0; i < rows_of(joint.type); ++i) {
      double g = tmp[i].g;
      if (joint.unilateral) g = joint.type == JointType::point_on_plane ? std::max(0.0, -g) : std::max(0.0, g);
      worst = std::max(worst, std::abs(g));
    }
  }
  return worst;
}

}  // namespace abreast::mbd
