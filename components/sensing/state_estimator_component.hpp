#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "components/finite_sample.hpp"
#include "components/runtime/component.hpp"
#include "components/sensing/estimation/state_estimator.hpp"
#include "components/sensing/headless/estimator_setup.hpp"

namespace icosa::components::sensing {

// Publishes robot_state, the state every controller reads, for each of its robots: what a
// real robot's estimator can know. `source: sensors` estimates it from the end caps'
// end_cap_sensors and beacon_ranges alone (components/sensing/estimation, docs/estimation.md),
// one independent estimator per robot, at every instant of the `clock` topic (a repeated
// instant, a world waiting in lockstep, gets the same estimate again); `source: ground_truth`
// copies the world's ground_truth (state_from_ground_truth), to compare a mission on the
// truth with the same mission on estimates. The default is the mission's `state:`
// (estimated: sensors).
//
// Parameters: robot_ids [0], source (sensors | ground_truth; default from the mission);
// for sensors: world_file (the world the robots start in: their models, start positions and
// the sensors' settings of its `sensors:`), world_robots (each robot id's index in the world
// file; default the id itself), or, for a robot of no world file (a real one), model
// (a preset, default superball) and start_m [x, y] per robot; contact_switches true (false:
// the base face from the IMUs and the geometry alone).
//
// Untrusted input (any program may publish sensor samples): a sample with a number that is
// not finite is dropped, counted and reported (component_status warning) at its robot's first.
//
// Health: when a robot's sensors degrade (a dead, stuck or inconsistent sensor, more than
// 5 % of an end cap's samples missing), or recover, it reports which on component_status
// (warning; ok again once all are fine) and marks the end caps in degraded_end_caps.
class StateEstimatorComponent final : public runtime::Component {
 public:
  using Component::Component;

  long states_published() const { return published_.load(); }
  // Sensor samples dropped as not finite (any thread).
  long dropped_samples() const { return dropped_.total(); }

 private:
  struct Robot {
    estimation::StateEstimator estimator;
    std::optional<msg::RobotState> last;
    std::string health;             // describe_health of the last estimate
    std::optional<double> first_s;  // the first estimate's time
  };

  void on_configure(runtime::Parameters& params) override;
  bool observes_ground_truth() const override { return copy_truth_; }
  void configure_estimators(runtime::Parameters& params, const std::vector<std::uint32_t>& ids);
  void add_estimator(std::uint32_t id, const headless::EstimatorSetup& setup);
  void on_truth(const msg::GroundTruth& truth);
  void on_clock(const msg::Clock& clock);
  // Adds a sensor sample to its robot's estimator; one with a number that is not finite is
  // dropped, counted, and reported at its robot's first (any program may publish them).
  template <class Message, class Sample>
  void on_sample(const Message& message, const Sample& sample);
  void publish_estimate(std::uint32_t id, Robot& robot, double time_s);
  // component_status: every robot's degraded sensors, or ok.
  void report_health();

  std::set<std::uint32_t> robots_;
  std::map<std::uint32_t, Robot> estimators_;
  bool copy_truth_ = false;
  std::atomic<long> published_{0};
  DroppedSamples dropped_;
  runtime::Publisher<msg::RobotState> out_;
};

}  // namespace icosa::components::sensing
