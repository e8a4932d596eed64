#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "components/finite_sample.hpp"
#include "components/runtime/component.hpp"
#include "coordination/domains/poi_field.hpp"
#include "coordination/helm/helm_policy.hpp"
#include "sim/abstract/abstract_world.hpp"

namespace icosa::components::coordinator {

// The HELM coordinator on DDS (dissertation section 6.2): at every decision
// period of sim time it picks each robot's POI with a learned
// coordination::helm::HelmPolicy (the task whose low-level state has the highest
// max_a Q) and publishes one task_assignment and one goal (the POI's
// position) per robot. Robots are given to the policy ordered by robot_id,
// each as its body position and heading (yaw of the body orientation).
//
// Decisions are taken at sim times 0, T, 2T, ... read from the robot_state
// stamps, so they follow the world however the container's clock runs. With
// robot_ids set, the decision for time t is taken once every listed robot
// has a state stamped at or after t; without it, on the newest complete
// round of states stamped at or after t (complete once a newer state
// arrives), for every robot seen so far. Nothing is decided before the
// poi_set (latched) has arrived. Assignments and goals are stamped t.
//
// Parameters: policy_file (required; `icosa learn coordinate` writes one),
// decision_period_s 5, goal_tolerance_m 1, robot_ids (default: every robot
// seen on robot_state), seed 1 (ties between equal task values break at random),
// heading_from "motion" (the direction a robot moved since the last decision, once it moved
// min_motion_m 0.5; its body yaw until then: a tumbling tensegrity's yaw jumps with every
// flop and says nothing about where it rolls; the rolling world's robots face where they go)
// or "orientation" (the body yaw),
// publish_goals true (false where a router turns assignments into
// paths and goals).
//
// Untrusted input (any program may publish robot_state and poi_set): a robot_state with a
// number that is not finite, or stamped before sim time 0, is dropped, and so is one off the
// coordinator's timeline: stamped more than max(10 decision periods, 60 s) ahead of or behind
// the newest state it accepted, or before the round it decided last (a stale or foreign
// state: it neither moves the next decision nor resets the rounds). Only kOutlierRun (5) such
// states in a row, with no state on the timeline between them, mean the timeline itself
// moved (the world went back: a reset; a bag that loops or skips): the coordinator then
// starts over as if it had just started (robots forgotten, the next decision for time 0).
// Each dropped state is counted and the first of each robot reported as a component_status
// warning. The very first state it sees has nothing to be compared with: a forged first
// stamp is accepted, and left behind by the run rule once the real states come. POIs whose
// position or value is not finite are left out of the poi_set (reported once per set).
class HelmCoordinator final : public runtime::Component {
 public:
  using Component::Component;
  ~HelmCoordinator() override;

  // Decisions taken so far (read after shutdown, or from callbacks).
  long decisions() const { return decisions_; }
  // robot_state samples dropped (not finite, or off the timeline); any thread.
  long dropped_states() const { return dropped_states_.total(); }
  // How many states off the timeline in a row move the timeline (see above).
  static constexpr int kOutlierRun = 5;

 private:
  struct Robot {
    sim::abstract::AbstractRobot pose;  // heading: see heading_from
    double yaw_rad = 0.0;               // of the body orientation
    double stamp_s = -1.0;
    std::optional<coordination::domains::Vec2> at_last_decision;
    std::optional<double> motion_heading_rad;
  };

  void on_configure(runtime::Parameters& params) override;
  void on_state(const msg::RobotState& state);
  void on_pois(const msg::PoiSet& pois);
  bool due(double stamp_s) const;
  void decide(double time_s);
  // The sim time of the next decision: a whole number of periods.
  double next_decision_s() const { return static_cast<double>(next_round_) * period_s_; }
  // Why a state stamped t is off the timeline ("" when it is on it).
  std::string off_timeline(double t) const;
  // Counts a dropped state; reports the first of its robot.
  void drop_state(std::uint32_t robot_id, const std::string& why);

  std::unique_ptr<coordination::helm::HelmPolicy> policy_;
  double period_s_ = 5.0;
  double tolerance_m_ = 1.0;
  bool publish_goals_ = true;
  bool heading_from_motion_ = true;
  double min_motion_m_ = 0.5;
  std::mt19937_64 tie_rng_;
  std::vector<std::uint32_t> listed_ids_;
  std::map<std::uint32_t, Robot> robots_;
  std::vector<coordination::domains::Poi> pois_;
  std::vector<std::int32_t> poi_ids_;
  bool have_pois_ = false;
  std::int64_t next_round_ = 0;  // the next decision is for next_round_ * period_s_
  double newest_stamp_s_ = -1.0;
  int outliers_in_a_row_ = 0;
  std::atomic<long> decisions_{0};
  DroppedSamples dropped_states_;
  std::vector<sim::abstract::AbstractRobot> scratch_robots_;
  runtime::Publisher<msg::TaskAssignment> assignments_out_;
  runtime::Publisher<msg::Goal> goals_out_;
};

// The heading (yaw about z) of a body orientation.
double heading_of(const msg::Quaternion& q);

}  // namespace icosa::components::coordinator
