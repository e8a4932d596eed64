#pragma once

#include <array>
#include <vector>

#include "components/sensing/estimation/estimator_config.hpp"
#include "components/sensing/estimation/robot_estimate.hpp"
#include "sim/sensors/end_cap_sample.hpp"

// Which end-cap sensors to trust (docs/estimation.md, "Health"): dead (flagged by the
// firmware, or silent), stuck (bit-identical readings where noise would change them, or a
// switch that disagrees with the settled pose), inconsistent (an IMU that disagrees with the
// others), and the share of samples that never came.
namespace icosa::components::sensing::estimation {

// What a settled pose says of one switch.
enum class SwitchEvidence {
  agrees,     // pressed under the base, or released above it
  disagrees,  // released under the base, or pressed in the robot's top: nothing reaches there
  aside,      // pressed beside the base: an obstacle, or stuck
};

class SensorHealth {
 public:
  SensorHealth(std::size_t end_caps, const HealthRules& rules, double rate_hz);

  // Every epoch with end-cap samples, before them: how many samples every end cap owes by
  // now follows from the time since the first and the rate.
  void expect_epoch(double time_s);
  void observe(const sim::sensors::EndCapSample& sample);
  // An IMU's disagreement with the others at one quiet epoch (true: beyond the rule's sigmas).
  void observe_imu_agreement(std::size_t end_cap, bool disagrees);
  // A switch compared with the settled pose's geometry over dt, on base face `face`.
  void observe_contact(std::size_t end_cap, SwitchEvidence evidence, int face, double dt);

  bool imu_usable(std::size_t end_cap) const;
  bool contact_usable(std::size_t end_cap) const;
  bool tension_usable(std::size_t end_cap, std::size_t cable) const;
  EndCapHealth health(std::size_t end_cap) const;

 private:
  struct Cap {
    bool heard = false;
    double last_time_s = 0.0;
    long received = 0;
    bool imu_flagged = false, contact_flagged = false;
    std::array<bool, 2> tension_flagged{};
    sim::sensors::ImuReading last_imu;
    std::array<double, 2> last_tension{};
    int imu_repeats = 0;
    std::array<int, 2> tension_repeats{};
    int imu_disagreements = 0, imu_agreements = 0;
    bool imu_inconsistent = false;
    double contact_disagree_s = 0.0;
    std::vector<int> aside_faces;  // the distinct faces it was pressed beside, in a row
    bool contact_stuck = false;
  };
  bool silent(const Cap& cap) const;
  bool repeats(int count) const;

  HealthRules rules_;
  double rate_hz_;
  std::vector<Cap> caps_;
  long expected_ = 0;
  double now_s_ = 0.0;
  double first_s_ = 0.0;
};

}  // namespace icosa::components::sensing::estimation
