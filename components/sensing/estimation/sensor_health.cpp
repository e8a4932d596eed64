#include "components/sensing/estimation/sensor_health.hpp"

#include <algorithm>
#include <cmath>

namespace icosa::components::sensing::estimation {
namespace {

bool same(const sim::geometry::Vec3& a, const sim::geometry::Vec3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
// Any of the three sensors repeating itself: one may stick while the others still read.
bool repeated(const sim::sensors::ImuReading& a, const sim::sensors::ImuReading& b) {
  return same(a.specific_force_m_s2, b.specific_force_m_s2) ||
         same(a.angular_rate_rad_s, b.angular_rate_rad_s) ||
         same(a.magnetic_field_ut, b.magnetic_field_ut);
}

}  // namespace

SensorHealth::SensorHealth(std::size_t end_caps, const HealthRules& rules, double rate_hz)
    : rules_(rules), rate_hz_(rate_hz), caps_(end_caps) {}

void SensorHealth::expect_epoch(double time_s) {
  if (expected_ == 0) first_s_ = time_s;
  expected_ = std::max(expected_, std::lround((time_s - first_s_) * rate_hz_) + 1);
  now_s_ = std::max(now_s_, time_s);
}

void SensorHealth::observe(const sim::sensors::EndCapSample& sample) {
  if (sample.end_cap >= caps_.size()) return;
  Cap& cap = caps_[sample.end_cap];
  // A repeat only counts between consecutive samples that both read something.
  const bool had = cap.heard && !cap.imu_flagged;
  cap.imu_repeats =
      had && sample.imu_ok && repeated(sample.imu, cap.last_imu) ? cap.imu_repeats + 1 : 0;
  for (std::size_t c = 0; c < 2; ++c) {
    const double tension = sample.cables[c].tension_n;
    const bool repeat = cap.heard && sample.cables[c].tension_ok && tension == cap.last_tension[c];
    cap.tension_repeats[c] = repeat ? cap.tension_repeats[c] + 1 : 0;
    cap.last_tension[c] = tension;
    cap.tension_flagged[c] = !sample.cables[c].tension_ok;
  }
  cap.heard = true;
  cap.last_time_s = std::max(cap.last_time_s, sample.time_s);
  ++cap.received;
  cap.last_imu = sample.imu;
  cap.imu_flagged = !sample.imu_ok;
  cap.contact_flagged = !sample.contact_ok;
}

void SensorHealth::observe_imu_agreement(std::size_t end_cap, bool disagrees) {
  Cap& cap = caps_[end_cap];
  cap.imu_disagreements = disagrees ? cap.imu_disagreements + 1 : 0;
  cap.imu_agreements = disagrees ? 0 : cap.imu_agreements + 1;
  if (cap.imu_disagreements >= rules_.inconsistent_after_samples) cap.imu_inconsistent = true;
  if (cap.imu_agreements >= rules_.inconsistent_after_samples) cap.imu_inconsistent = false;
}

void SensorHealth::observe_contact(std::size_t end_cap, SwitchEvidence evidence, int face,
                                   double dt) {
  Cap& cap = caps_[end_cap];
  cap.contact_disagree_s =
      evidence == SwitchEvidence::disagrees ? cap.contact_disagree_s + dt : 0.0;
  if (evidence == SwitchEvidence::agrees) cap.aside_faces.clear();
  // Distinct faces: a robot rocking against a wall between two faces is one obstacle.
  if (evidence == SwitchEvidence::aside &&
      std::find(cap.aside_faces.begin(), cap.aside_faces.end(), face) == cap.aside_faces.end()) {
    cap.aside_faces.push_back(face);
  }
  // Latched: a switch that stays as it is while the pose says otherwise tells nothing later.
  // Pressed beside the base, one obstacle may hold it on a face or two; on more, it is stuck.
  if (cap.contact_disagree_s > rules_.contact_disagree_s ||
      static_cast<int>(cap.aside_faces.size()) >= rules_.contact_aside_faces) {
    cap.contact_stuck = true;
  }
}

bool SensorHealth::silent(const Cap& cap) const {
  const double since = cap.heard ? cap.last_time_s : first_s_;
  return expected_ > 0 && now_s_ - since > rules_.silent_after_s;
}

bool SensorHealth::repeats(int count) const {
  return rules_.stuck_after_samples > 0 && count >= rules_.stuck_after_samples;
}

bool SensorHealth::imu_usable(std::size_t end_cap) const {
  return health(end_cap).imu == SensorCondition::ok;
}
bool SensorHealth::contact_usable(std::size_t end_cap) const {
  return health(end_cap).contact == SensorCondition::ok;
}
bool SensorHealth::tension_usable(std::size_t end_cap, std::size_t cable) const {
  return health(end_cap).tension[cable] == SensorCondition::ok;
}

EndCapHealth SensorHealth::health(std::size_t end_cap) const {
  const Cap& cap = caps_[end_cap];
  EndCapHealth out;
  const bool quiet = silent(cap) || !cap.heard;
  out.imu = quiet || cap.imu_flagged   ? SensorCondition::dead
            : repeats(cap.imu_repeats) ? SensorCondition::stuck
            : cap.imu_inconsistent     ? SensorCondition::inconsistent
                                       : SensorCondition::ok;
  out.contact = quiet || cap.contact_flagged ? SensorCondition::dead
                : cap.contact_stuck          ? SensorCondition::stuck
                                             : SensorCondition::ok;
  for (std::size_t c = 0; c < 2; ++c) {
    out.tension[c] = quiet || cap.tension_flagged[c]   ? SensorCondition::dead
                     : repeats(cap.tension_repeats[c]) ? SensorCondition::stuck
                                                       : SensorCondition::ok;
  }
  const double expected = static_cast<double>(expected_);
  out.missing_fraction =
      expected_ > 0 ? std::clamp(1.0 - static_cast<double>(cap.received) / expected, 0.0, 1.0)
                    : 0.0;
  return out;
}

}  // namespace icosa::components::sensing::estimation
