// See simulation_output.hpp.
#include "io/simulation_output.hpp"

#include <array>
#include <algorithm>
#include <cmath>
#include <string_view>

#include "io/netcdf_file.hpp"

namespace abreast::io {
namespace {

// The output variable of a hydrodynamic element type (0-4), −1 for other elements.
int component_of(std::string_view type) {
  if (type == "wave_excitation") return 0;
  if (type == "radiation" || type == "added_mass_antisymmetric") return 1;
  if (type == "hydrostatic") return 2;
  if (type == "wave_drift") return 3;
  if (type == "viscous_damping") return 4;
  return -1;
}

// roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll).
mbd::Vec3 roll_pitch_yaw(const mbd::Mat3& R) {
  return {std::atan2(R(2, 1), R(2, 2)), -std::asin(std::clamp(R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

}  // namespace

SimulationRecord::SimulationRecord(const mbd::Model& model) {
  for (const auto& b : model.bodies) {
    bodies.push_back(b.name);
    c0_.push_back(b.position);
    R0_.push_back(b.orientation.toRotationMatrix());
  }
  for (const auto& j : model.joints) joints.push_back(j.name);
  force_elements = model.force_element_names();
  for (const auto& e : model.elements) floating = floating || component_of(e->type()) >= 0;
  mass_schedules = !model.mass_schedules.empty();
  // Mooring lines: the simulator's elements are the model's forces, then its elements.
  for (std::size_t i = 0; i < model.elements.size(); ++i) {
    const auto* line = dynamic_cast<const mooring::MooringLine*>(model.elements[i].get());
    if (!line) continue;
    const mooring::LineSpec& spec = line->spec();
    const int l = static_cast<int>(lines.size());
    lines.push_back(spec.name);
    line_element_.push_back(static_cast<int>(model.forces.size() + i));
    line_length.push_back(spec.length());
    line_elements.push_back(spec.element_count());
    double mbl = mooring::kNaN;
    for (const auto& seg : spec.segments)
      if (!std::isnan(seg.type.mbl)) mbl = std::isnan(mbl) ? seg.type.mbl : std::min(mbl, seg.type.mbl);
    line_mbl.push_back(mbl);
    double s = 0.0;
    node_line.push_back(l);
    node_arc_length.push_back(s);
    for (const auto& seg : spec.segments)
      for (int e = 0; e < seg.elements; ++e) {
        s += seg.length / seg.elements;
        node_line.push_back(l);
        node_arc_length.push_back(s);
        element_line.push_back(l);
      }
  }
}

std::array<double, 6> SimulationRecord::body_motion(const mbd::BodyState& s, std::size_t b) const {
  const mbd::Vec3 d = s.position - c0_[b];
  const mbd::Vec3 a = roll_pitch_yaw(s.orientation.toRotationMatrix() * R0_[b].transpose());
  return {d.x(), d.y(), d.z(), a.x(), a.y(), a.z()};
}

void SimulationRecord::append(const mbd::Simulator& sim) {
  auto push3 = [](std::vector<double>& v, const mbd::Vec3& x) { v.insert(v.end(), {x.x(), x.y(), x.z()}); };
  time.push_back(sim.time());
  for (const auto& s : sim.state()) {
    push3(position, s.position);
    push3(velocity, s.velocity);
    push3(angular_velocity, s.angular_velocity);
    orientation.insert(orientation.end(), {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()});
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const mbd::JointLoad load = sim.joint_load(static_cast<int>(j));
    push3(joint_force, load.force);
    push3(joint_torque, load.moment);
  }
  kinetic_energy.push_back(sim.kinetic_energy());
  potential_energy.push_back(sim.potential_energy());
  constraint_violation.push_back(sim.constraint_violation());
  double pc = 0.0, pn = 0.0;
  for (int e = 0; e < sim.element_count(); ++e) {
    const double c = sim.element_conservative_power(e), n = sim.element_non_conservative_power(e);
    element_force.push_back(sim.element_force(e));
    element_energy.push_back(sim.element_potential_energy(e));
    element_power_conservative.push_back(c);
    element_power_non_conservative.push_back(n);
    pc += c;
    pn += n;
  }
  power_conservative.push_back(pc);
  power_non_conservative.push_back(pn);
  if (mass_schedules)
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const mbd::BodyMassProperties& p = sim.mass_properties(static_cast<int>(b));
      body_mass.push_back(p.mass);
      push3(body_cog, p.center);
    }
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const auto& line = dynamic_cast<const mooring::MooringLine&>(sim.element(line_element_[l]));
    // Before the first step the line has no multipliers: its outputs at t = 0 are given.
    const bool start = sim.data().steps == 0;
    if (start && l >= line_initial.size()) {
      const double nan = mooring::kNaN;
      fairlead_tension.push_back(nan);
      anchor_tension.push_back(nan);
      push3(fairlead_force, mbd::Vec3::Constant(nan));
      push3(anchor_force, mbd::Vec3::Constant(nan));
      touchdown.push_back(nan);
      grounded_length.push_back(nan);
      for (int n = 0; n < line.node_count(); ++n) push3(node_position, line.node_position(n));
      element_tension.insert(element_tension.end(), static_cast<std::size_t>(line_elements[l]), nan);
      continue;
    }
    const mooring::LineOutput& o = start ? line_initial[l] : line.output();
    fairlead_tension.push_back(o.fairlead_force.norm());
    anchor_tension.push_back(o.anchor_force.norm());
    push3(fairlead_force, o.fairlead_force);
    push3(anchor_force, o.anchor_force);
    touchdown.push_back(o.touchdown);
    grounded_length.push_back(o.grounded_length);
    for (int n = 0; n < line.node_count(); ++n) push3(node_position, line.node_position(n));
    element_tension.insert(element_tension.end(), o.element_tension.begin(), o.element_tension.end());
  }
  if (!floating) return;
  const std::size_t nb = bodies.size();
  for (std::size_t b = 0; b < nb; ++b) {
    const std::array<double, 6> m = body_motion(sim.state()[b], b);
    motion.insert(motion.end(), m.begin(), m.end());
  }
  std::vector<double>* out[5] = {&excitation_force, &radiation_force, &hydrostatic_force, &drift_force, &viscous_force};
  const std::size_t base = out[0]->size();
  for (auto* v : out) v->resize(base + 6 * nb, 0.0);
  for (int e = 0; e < sim.element_count(); ++e) {
    const mbd::Force& el = sim.element(e);
    const int c = component_of(el.type());
    if (c < 0) continue;
    scratch_.setZero(static_cast<Eigen::Index>(6 * el.bodies().size()));
    if (!sim.element_body_forces(e, scratch_)) continue;
    for (std::size_t i = 0; i < el.bodies().size(); ++i) {
      const int b = el.bodies()[i];
      if (b < 0) continue;
      for (int k = 0; k < 6; ++k)
        (*out[c])[base + 6 * static_cast<std::size_t>(b) + static_cast<std::size_t>(k)] += scratch_[static_cast<Eigen::Index>(6 * i + k)];
    }
  }
}

const std::vector<RecordSeries>& record_series() {
  using R = SimulationRecord;
  static const std::vector<RecordSeries> series = {
      {"time", &R::time},
      {"position", &R::position},
      {"velocity", &R::velocity},
      {"angular_velocity", &R::angular_velocity},
      {"orientation", &R::orientation},
      {"joint_force", &R::joint_force},
      {"joint_torque", &R::joint_torque},
      {"kinetic_energy", &R::kinetic_energy},
      {"potential_energy", &R::potential_energy},
      {"constraint_violation", &R::constraint_violation},
      {"element_force", &R::element_force},
      {"element_energy", &R::element_energy},
      {"element_power_conservative", &R::element_power_conservative},
      {"element_power_non_conservative", &R::element_power_non_conservative},
      {"power_conservative", &R::power_conservative},
      {"power_non_conservative", &R::power_non_conservative},
      {"motion", &R::motion},
      {"excitation_force", &R::excitation_force},
      {"radiation_force", &R::radiation_force},
      {"hydrostatic_force", &R::hydrostatic_force},
      {"drift_force", &R::drift_force},
      {"viscous_force", &R::viscous_force},
      {"wave_elevation", &R::wave_elevation},
      {"body_mass", &R::body_mass},
      {"body_cog", &R::body_cog},
      {"fairlead_tension", &R::fairlead_tension},
      {"anchor_tension", &R::anchor_tension},
      {"touchdown", &R::touchdown},
      {"grounded_length", &R::grounded_length},
      {"fairlead_force", &R::fairlead_force},
      {"anchor_force", &R::anchor_force},
      {"node_position", &R::node_position},
      {"element_tension", &R::element_tension},
      {"arm_angles", &R::arm_angles},
      {"relative_motion", &R::relative_motion},
      {"gap_width", &R::gap_width},
  };
  return series;
}

void write_simulation(const std::filesystem::path& path, const SimulationRecord& r, const OutputAttributes& attr) {
  NetcdfFile::write(path, [&](NetcdfFile& nc) {
    const int t = nc.define_dimension("time", r.time.size());
    const int b = nc.define_dimension("body", r.bodies.size());
    const int j = nc.define_dimension("joint", r.joints.size());
    const int xyz = nc.define_dimension("xyz", 3);
    const int quat = nc.define_dimension("quat", 4);
    // The element budget is written when the record carries it (one value per time and
    // element); a record filled by hand with the body and joint histories only has none.
    const std::size_t nt = r.time.size(), ne = r.force_elements.size();
    const bool budget = r.power_conservative.size() == nt && r.power_non_conservative.size() == nt &&
                        r.element_force.size() == nt * ne && r.element_energy.size() == nt * ne &&
                        r.element_power_conservative.size() == nt * ne &&
                        r.element_power_non_conservative.size() == nt * ne;
    const int fe = budget ? nc.define_dimension("force_element", ne) : -1;
    const bool fl = r.floating && r.motion.size() == nt * r.bodies.size() * 6;
    const bool rel = !r.relative_body1.empty() && r.relative_motion.size() == nt * 6;
    const int dof = fl || rel ? nc.define_dimension("dof", 6) : -1;
    const bool gauges = !r.points.empty() && r.wave_elevation.size() == nt * r.points.size();
    const int pt = gauges ? nc.define_dimension("point", r.points.size()) : -1;
    const timedomain::FloatingReport* rep = r.floating_report.get();
    const bool kernels = rep && rep->kernels.n_samples() > 0 && static_cast<int>(r.floating_dofs.size()) == rep->n_dofs;
    const bool ainf = rep && static_cast<int>(r.floating_dofs.size()) == rep->n_dofs && rep->added_mass_infinite.rows() == rep->n_dofs;
    const int hd_i = ainf ? nc.define_dimension("influenced_dof", r.floating_dofs.size()) : -1;
    const int hd_r = ainf ? nc.define_dimension("radiating_dof", r.floating_dofs.size()) : -1;
    const int kt = kernels ? nc.define_dimension("kernel_time", static_cast<std::size_t>(rep->kernels.n_samples())) : -1;
    // Mooring lines: written when the record carries them.
    const std::size_t nl = r.lines.size(), nn = r.node_line.size(), nel = r.element_line.size();
    const bool moor = nl > 0 && r.fairlead_tension.size() == nt * nl && r.anchor_tension.size() == nt * nl &&
                      r.touchdown.size() == nt * nl && r.grounded_length.size() == nt * nl &&
                      r.fairlead_force.size() == nt * nl * 3 && r.anchor_force.size() == nt * nl * 3 &&
                      r.node_position.size() == nt * nn * 3 && r.element_tension.size() == nt * nel &&
                      r.line_length.size() == nl && r.line_mbl.size() == nl && r.line_elements.size() == nl &&
                      r.node_arc_length.size() == nn;
    const bool gapw = !r.gaps.empty() && r.gap_width.size() == nt * r.gaps.size();
    const int gp = gapw ? nc.define_dimension("gap", r.gaps.size()) : -1;
    const int ln = moor ? nc.define_dimension("line", nl) : -1;
    const int nd = moor ? nc.define_dimension("node", nn) : -1;
    const int el = moor ? nc.define_dimension("element", nel) : -1;
    auto var = [&](const char* name, std::vector<int> dims, const char* units, const char* what) {
      const int v = nc.define_double(name, dims);
      nc.put_attribute(v, "units", std::string(units));
      nc.put_attribute(v, "long_name", std::string(what));
      return v;
    };
    const int v_time = var("time", {t}, "s", "time");
    const int v_body = nc.define_string("body", {b});
    const int v_joint = nc.define_string("joint", {j});
    const int v_xyz = nc.define_string("xyz", {xyz});
    const int v_quat = nc.define_string("quat", {quat});
    const int v_fe = budget ? nc.define_string("force_element", {fe}) : -1;
    const int v_pos = var("position", {t, b, xyz}, "m", "centre of gravity, global frame");
    const int v_ori = var("orientation", {t, b, quat}, "1", "unit quaternion body to global, w first");
    const int v_vel = var("velocity", {t, b, xyz}, "m s-1", "velocity of the centre of gravity, global frame");
    const int v_ang = var("angular_velocity", {t, b, xyz}, "rad s-1", "angular velocity, global frame");
    const int v_jf = var("joint_force", {t, j, xyz}, "N", "force body1 exerts on body2 at the joint point, global");
    const int v_jt = var("joint_torque", {t, j, xyz}, "N m", "moment body1 exerts on body2 about the joint point, global");
    const int v_ke = var("kinetic_energy", {t}, "J", "kinetic energy");
    const int v_pe = var("potential_energy", {t}, "J", "gravity and elastic potential energy");
    const int v_cv = var("constraint_violation", {t}, "m", "max |g| over the hard joint rows (m or rad)");
    int v_ef = -1, v_ee = -1, v_epc = -1, v_epn = -1, v_pc = -1, v_pn = -1;
    if (budget) {
      v_ef = var("element_force", {t, fe}, "N", "tension (spring, hawser), reaction (fender) or |F| (applied)");
      v_ee = var("element_energy", {t, fe}, "J", "energy stored in the force element");
      v_epc = var("element_power_conservative", {t, fe}, "W", "power of the conservative part, -dV/dt");
      v_epn = var("element_power_non_conservative", {t, fe}, "W",
                            "power of damping and applied loads on the bodies");
      v_pc = var("power_conservative", {t}, "W", "sum of element_power_conservative");
      v_pn = var("power_non_conservative", {t}, "W",
                           "sum of element_power_non_conservative = d(kinetic + potential energy)/dt");
    }
    int v_dof = -1, v_mot = -1, v_comp[5] = {-1, -1, -1, -1, -1}, v_px = -1, v_py = -1, v_eta = -1;
    int v_hi = -1, v_hr = -1, v_ainf = -1, v_kt = -1, v_k = -1, v_cs = -1;
    const char* comp_names[5] = {"excitation_force", "radiation_force", "hydrostatic_force", "drift_force", "viscous_force"};
    const char* comp_what[5] = {"first-order wave excitation at the COG, global (force N; moment N m)",
                                "radiation memory force -mu(t) (the A_inf part is in the mass), global",
                                "hydrostatic restoring -C dx plus the buoyancy at rest, global",
                                "mean and slow drift (Newman), global", "viscous damping, global"};
    if (fl || rel) v_dof = nc.define_string("dof", {dof});
    if (fl) {
      v_mot = var("motion", {t, b, dof}, "m or rad",
                  "COG displacement from t = 0 (global) and roll, pitch, yaw of R R0^T (R = Rz Ry Rx)");
      for (int c = 0; c < 5; ++c) v_comp[c] = var(comp_names[c], {t, b, dof}, "N or N m", comp_what[c]);
    }
    const bool masses = r.mass_schedules && r.body_mass.size() == nt * r.bodies.size() &&
                        r.body_cog.size() == 3 * nt * r.bodies.size();
    int v_bm = -1, v_bc = -1;
    if (masses) {
      v_bm = var("body_mass", {t, b}, "kg", "mass of the body (follow_transfer: along the cargo transfer)");
      v_bc = var("body_cog", {t, b, xyz}, "m", "centre of gravity minus position (the reference point), body axes");
    }
    int v_rel = -1, v_gap = -1, v_gw = -1;
    if (rel) {
      v_rel = var("relative_motion", {t, dof}, "m or rad",
                  "motion of the second relative_motion body minus that of the first (the Yaw column: relative yaw)");
      nc.put_attribute(v_rel, "body1", r.relative_body1);
      nc.put_attribute(v_rel, "body2", r.relative_body2);
    }
    if (gapw) {
      v_gap = nc.define_string("gap", {gp});
      v_gw = var("gap_width", {t, gp}, "m", "direction . (x2 - x1) of the gap station's points, moving with the bodies");
    }
    if (gauges) {
      v_px = var("point_x", {pt}, "m", "wave gauge x");
      v_py = var("point_y", {pt}, "m", "wave gauge y");
      v_eta = var("wave_elevation", {t, pt}, "m", "incident wave elevation (ramped), as the excitation sees it");
    }
    if (ainf) {
      v_hi = nc.define_string("influenced_dof", {hd_i});
      v_hr = nc.define_string("radiating_dof", {hd_r});
      v_ainf = var("added_mass_infinite", {hd_r, hd_i}, "kg, kg m, kg m2", "A_inf used in the mass block");
      if (r.connection_stiffness.size() == r.floating_dofs.size() * r.floating_dofs.size())
        v_cs = var("connection_stiffness", {hd_r, hd_i}, "N m-1, N rad-1, N m m-1, N m rad-1",
                   "C_ext: the connections linearised at the static equilibrium, -df_i/dq_j (study/linearise.hpp)");
    }
    if (kernels) {
      v_kt = var("kernel_time", {kt}, "s", "time of the retardation kernel samples");
      v_k = var("retardation_kernel", {kt, hd_r, hd_i}, "N m-1, N rad-1, N m m-1, N m rad-1", "K(t) = (2/pi) int B(w) cos(wt) dw");
    }
    int v_ln = -1, v_llen = -1, v_lel = -1, v_lmbl = -1, v_nline = -1, v_eline = -1, v_narc = -1;
    int v_ft = -1, v_at = -1, v_td = -1, v_gl = -1, v_ff = -1, v_af = -1, v_np = -1, v_et = -1;
    if (moor) {
      v_ln = nc.define_string("line", {ln});
      v_llen = var("line_length", {ln}, "m", "unstretched length of the line");
      v_lel = nc.define_int("line_elements", {ln});
      nc.put_attribute(v_lel, "long_name", std::string("ANCF cable elements of the line"));
      v_lmbl = var("line_mbl", {ln}, "N", "smallest minimum breaking load of the line's segments (NaN: none given)");
      v_nline = nc.define_int("node_line", {nd});
      nc.put_attribute(v_nline, "long_name", std::string("index of the node's line"));
      v_eline = nc.define_int("element_line", {el});
      nc.put_attribute(v_eline, "long_name", std::string("index of the element's line"));
      v_narc = var("node_arc_length", {nd}, "m", "unstretched arc length of the node from its line's anchor");
      v_ft = var("fairlead_tension", {t, ln}, "N", "magnitude of the force the line exerts on its fairlead");
      v_at = var("anchor_tension", {t, ln}, "N", "magnitude of the force the line exerts on its anchor");
      v_td = var("touchdown", {t, ln}, "m",
                 "unstretched arc length from the anchor of the touchdown point (NaN: the line does not touch the seabed)");
      v_gl = var("grounded_length", {t, ln}, "m", "unstretched length of the elements with both nodes on the seabed");
      v_ff = var("fairlead_force", {t, ln, xyz}, "N", "force the line exerts on its fairlead, global");
      v_af = var("anchor_force", {t, ln, xyz}, "N", "force the line exerts on its anchor, global");
      v_np = var("node_position", {t, nd, xyz}, "m", "position of the line's node, global");
      v_et = var("element_tension", {t, el}, "N", "axial force of the element (mean over its Gauss points)");
    }
    if (rep) {
      nc.put_attribute(NetcdfFile::kGlobal, "added_mass_infinite_source",
                       std::string(rep->added_mass_infinite_from_bem ? "bem" : "ogilvie"));
      nc.put_attribute(NetcdfFile::kGlobal, "ogilvie_relative_spread", rep->ogilvie_relative_spread);
      nc.put_attribute(NetcdfFile::kGlobal, "kernel_memory_s", rep->kernels.memory);
      if (rep->convolution_block > 0) nc.put_attribute(NetcdfFile::kGlobal, "convolution_block", rep->convolution_block);
      if (rep->fit) {
        nc.put_attribute(NetcdfFile::kGlobal, "state_space_states", rep->fit->states);
        nc.put_attribute(NetcdfFile::kGlobal, "state_space_max_error", rep->fit->max_error);
        nc.put_attribute(NetcdfFile::kGlobal, "state_space_passivity_margin", rep->fit->passivity_margin);
        nc.put_attribute(NetcdfFile::kGlobal, "state_space_band_error", rep->fit->band_error);
      }
    }
    nc.put_attribute(NetcdfFile::kGlobal, "title", std::string("abreast multibody simulation"));
    nc.put_attribute(NetcdfFile::kGlobal, "abreast_version", std::string(ABREAST_VERSION));
    nc.put_attribute(NetcdfFile::kGlobal, "scenario", attr.scenario_file);
    nc.put_attribute(NetcdfFile::kGlobal, "time_step", attr.time_step);
    if (!attr.scenario_identity.empty())
      nc.put_attribute(NetcdfFile::kGlobal, "scenario_identity", attr.scenario_identity);
    nc.put_attribute(NetcdfFile::kGlobal, "integrator", std::string("SPOOK (Lacoursiere 2007), see docs/multibody.md"));
    if (!attr.summary.empty()) {
      std::string warnings;
      for (const auto& w : attr.warnings) warnings += w + "\n";
      nc.put_attribute(NetcdfFile::kGlobal, "summary", attr.summary);
      nc.put_attribute(NetcdfFile::kGlobal, "termination", attr.termination);
      nc.put_attribute(NetcdfFile::kGlobal, "wall_time_s", attr.wall_time_s);
      nc.put_attribute(NetcdfFile::kGlobal, "constraint_violation_max", attr.constraint_violation_max);
      nc.put_attribute(NetcdfFile::kGlobal, "energy_drift_max", attr.energy_drift_max);
      nc.put_attribute(NetcdfFile::kGlobal, "warnings", warnings);
      nc.put_attribute(NetcdfFile::kGlobal, "n_warnings", static_cast<int>(attr.warnings.size()));
    }
    const std::size_t na = r.arms.size();
    const bool arms = na > 0 && r.arm_angles.size() == nt * na * 3 && r.arm_limits.size() == na * 12 &&
                      r.arm_time_beyond_alarm.size() == na * 3 && r.arm_time_beyond_disconnect.size() == na * 3 &&
                      r.arm_first_disconnect_time.size() == na;
    int v_arm = -1, v_aa = -1, v_alim = -1, v_aang = -1, v_alname = -1, v_ata = -1, v_atd = -1, v_afd = -1;
    if (arms) {  // loading arms (docs/loading_arms.md)
      const int ar = nc.define_dimension("arm", na);
      const int aa = nc.define_dimension("arm_angle", 3);
      const int al = nc.define_dimension("arm_limit", 4);
      v_arm = nc.define_string("arm", {ar});
      v_aang = nc.define_string("arm_angle", {aa});
      v_alname = nc.define_string("arm_limit", {al});
      v_aa = var("arm_angles", {t, ar, aa}, "rad",
                 "slew from the initial heading, inboard arm from the vertical, outboard: angle between the arms");
      v_alim = var("arm_limits", {ar, aa, al}, "rad", "operating envelope: alarm and disconnection bands");
      v_ata = var("arm_time_beyond_alarm", {ar, aa}, "s", "time the angle spent outside its alarm band");
      v_atd = var("arm_time_beyond_disconnect", {ar, aa}, "s", "time the angle spent outside its disconnection band");
      v_afd = var("arm_first_disconnect_time", {ar}, "s", "first time any angle left its disconnection band (NaN: never)");
    }
    nc.put(v_time, r.time);
    if (arms) {
      nc.put(v_arm, r.arms);
      nc.put(v_aang, std::vector<std::string>{"slew", "inboard", "outboard"});
      nc.put(v_alname, std::vector<std::string>{"alarm_lo", "alarm_hi", "disconnect_lo", "disconnect_hi"});
      nc.put(v_aa, r.arm_angles);
      nc.put(v_alim, r.arm_limits);
      nc.put(v_ata, r.arm_time_beyond_alarm);
      nc.put(v_atd, r.arm_time_beyond_disconnect);
      nc.put(v_afd, r.arm_first_disconnect_time);
    }
    nc.put(v_body, r.bodies);
    nc.put(v_joint, r.joints);
    nc.put(v_xyz, std::vector<std::string>{"x", "y", "z"});
    nc.put(v_quat, std::vector<std::string>{"w", "x", "y", "z"});
    nc.put(v_pos, r.position);
    nc.put(v_ori, r.orientation);
    nc.put(v_vel, r.velocity);
    nc.put(v_ang, r.angular_velocity);
    nc.put(v_jf, r.joint_force);
    nc.put(v_jt, r.joint_torque);
    nc.put(v_ke, r.kinetic_energy);
    nc.put(v_pe, r.potential_energy);
    nc.put(v_cv, r.constraint_violation);
    if (budget) {
      nc.put(v_fe, r.force_elements);
      nc.put(v_ef, r.element_force);
      nc.put(v_ee, r.element_energy);
      nc.put(v_epc, r.element_power_conservative);
      nc.put(v_epn, r.element_power_non_conservative);
      nc.put(v_pc, r.power_conservative);
      nc.put(v_pn, r.power_non_conservative);
    }
    if (fl || rel) nc.put(v_dof, std::vector<std::string>{"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"});
    if (fl) {
      nc.put(v_mot, r.motion);
      const std::vector<double>* comp[5] = {&r.excitation_force, &r.radiation_force, &r.hydrostatic_force, &r.drift_force,
                                            &r.viscous_force};
      for (int c = 0; c < 5; ++c) nc.put(v_comp[c], *comp[c]);
    }
    if (masses) {
      nc.put(v_bm, r.body_mass);
      nc.put(v_bc, r.body_cog);
    }
    if (rel) nc.put(v_rel, r.relative_motion);
    if (gapw) {
      nc.put(v_gap, r.gaps);
      nc.put(v_gw, r.gap_width);
    }
    if (gauges) {
      std::vector<double> x, y;
      for (const auto& p : r.points) x.push_back(p.x()), y.push_back(p.y());
      nc.put(v_px, x);
      nc.put(v_py, y);
      nc.put(v_eta, r.wave_elevation);
    }
    if (moor) {
      nc.put(v_ln, r.lines);
      nc.put(v_llen, r.line_length);
      nc.put(v_lel, r.line_elements);
      nc.put(v_lmbl, r.line_mbl);
      nc.put(v_nline, r.node_line);
      nc.put(v_eline, r.element_line);
      nc.put(v_narc, r.node_arc_length);
      nc.put(v_ft, r.fairlead_tension);
      nc.put(v_at, r.anchor_tension);
      nc.put(v_td, r.touchdown);
      nc.put(v_gl, r.grounded_length);
      nc.put(v_ff, r.fairlead_force);
      nc.put(v_af, r.anchor_force);
      nc.put(v_np, r.node_position);
      nc.put(v_et, r.element_tension);
    }
    if (ainf) {
      nc.put(v_hi, r.floating_dofs);
      nc.put(v_hr, r.floating_dofs);
      // (radiating j, influenced i) as Capytaine's added_mass.
      std::vector<double> a;
      for (int j = 0; j < rep->n_dofs; ++j)
        for (int i = 0; i < rep->n_dofs; ++i) a.push_back(rep->added_mass_infinite(i, j));
      nc.put(v_ainf, a);
      if (v_cs >= 0) nc.put(v_cs, r.connection_stiffness);
    }
    if (kernels) {
      std::vector<double> tk, kv;
      for (int k = 0; k < rep->kernels.n_samples(); ++k) {
        tk.push_back(k * rep->kernels.time_step);
        for (int j = 0; j < rep->n_dofs; ++j)
          for (int i = 0; i < rep->n_dofs; ++i) kv.push_back(rep->kernels.K[static_cast<std::size_t>(k)](i, j));
      }
      nc.put(v_kt, tk);
      nc.put(v_k, kv);
    }
    write_run_answers(nc, attr.answers);  // io/run_answers_output.hpp
    write_run_stability(nc, attr.stability);  // io/stability_output.hpp
  });
}

}  // namespace abreast::io
