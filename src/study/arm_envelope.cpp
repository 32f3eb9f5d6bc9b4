// See arm_envelope.hpp.
#include "study/arm_envelope.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "mbd/loading_arm.hpp"

namespace abreast::study {

void set_up_arms(const io::ArmsScenario& arms, io::SimulationRecord& r) {
  for (const auto& a : arms.arms) {
    r.arms.push_back(a.spec.name);
    for (const auto& l : a.spec.envelope) r.arm_limits.insert(r.arm_limits.end(), {l.alarm_lo, l.alarm_hi, l.disconnect_lo, l.disconnect_hi});
  }
}

void record_arm_angles(const io::ArmsScenario& arms, const mbd::Simulator& sim, io::SimulationRecord& r) {
  for (const auto& a : arms.arms) {
    const auto angles = mbd::arm_angles(a, sim);
    r.arm_angles.insert(r.arm_angles.end(), angles.begin(), angles.end());
  }
}

void arm_envelope(const io::ArmsScenario& arms, io::SimulationRecord& r, SimulationSummary& m) {
  const std::size_t na = arms.arms.size();
  m.n_arms = static_cast<int>(na);
  std::string worst_alarm, worst_disconnect, first;
  for (std::size_t k = 0; k < na; ++k) {
    const mbd::LoadingArm& a = arms.arms[k];
    double first_k = std::nan("");
    for (int i = 0; i < mbd::kArmAngles; ++i) {
      const mbd::AngleLimits& l = a.spec.envelope[static_cast<std::size_t>(i)];
      const std::size_t off = 3 * k + static_cast<std::size_t>(i);
      const mbd::TimeBeyond al = mbd::time_beyond(r.time, r.arm_angles, off, 3 * na, l.alarm_lo, l.alarm_hi);
      const mbd::TimeBeyond dc = mbd::time_beyond(r.time, r.arm_angles, off, 3 * na, l.disconnect_lo, l.disconnect_hi);
      r.arm_time_beyond_alarm.push_back(al.time);
      r.arm_time_beyond_disconnect.push_back(dc.time);
      const std::string what = a.spec.name + " " + mbd::arm_angle_name(i);
      if (al.time > m.arm_alarm_time_max) m.arm_alarm_time_max = al.time, worst_alarm = what;
      if (dc.time > m.arm_disconnect_time_max) m.arm_disconnect_time_max = dc.time, worst_disconnect = what;
      if (!std::isnan(dc.first) && !(dc.first >= first_k)) first_k = dc.first;
    }
    r.arm_first_disconnect_time.push_back(first_k);
    if (!std::isnan(first_k) && !(first_k >= m.arm_first_disconnect_time)) {
      m.arm_first_disconnect_time = first_k;
      first = a.spec.name;
    }
  }
  m.arm_envelope = fmt::format("{} loading arms: beyond alarm {:.3g} s at most", na, m.arm_alarm_time_max);
  if (!worst_alarm.empty()) m.arm_envelope += " (" + worst_alarm + ")";
  m.arm_envelope += fmt::format(", beyond disconnection {:.3g} s", m.arm_disconnect_time_max);
  if (!worst_disconnect.empty()) m.arm_envelope += " (" + worst_disconnect + ")";
  m.arm_envelope += std::isnan(m.arm_first_disconnect_time)
                        ? std::string("; no disconnection")
                        : fmt::format("; first disconnection {} at t = {:.6g} s", first, m.arm_first_disconnect_time);
}

}  // namespace abreast::study
