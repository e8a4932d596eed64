#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "components/finite_sample.hpp"
#include "components/locomotion/instant_pairing.hpp"
#include "components/locomotion/robot_track.hpp"
#include "components/runtime/component.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_driver.hpp"

namespace icosa::components::locomotion {

// Rolls one robot toward its goal by flop and roll (a flop_roll policy of `icosa learn roll`)
// over DDS, from what any robot publishes, simulated or real: the contact flags, orientation
// and position of robot_state. It takes its route from the goal topic (target and tolerance),
// the path topic (waypoints, each reached within tolerance_m) or the goal_m parameter, and
// commands muscle_command once per control period of robot_state's sim time (stamped with
// the state's time, resent for a repeated state: a world in lockstep waiting for it, whose
// run then is the headless run); with no route, or before it has seen its robot rest on a
// face, it commands nothing new (mask 0). Near the route's end it makes the final approach
// (coordination/locomotion/flop_roll/final_approach.hpp); landed within tolerance it holds its
// motors where muscle_state's rest lengths (the motors' encoders) say they are, or, before any
// muscle_state, at the model's rest lengths, and once settled there it stops; a new goal or
// path starts it again.
//
// Parameters: policy_file (required), robot_id 0, goal_m [x, y] (optional),
// follow "any" (goal and path topics; "goal": only goal, as behind a router that moves the
// goal along its path; "path": only path), tolerance_m 1.0
// (about two flops: the robot moves in steps of 0.3-0.5 m and zigzags, so a tighter
// tolerance can leave it circling the goal),
// summary_file "" (else written at shutdown: start and end, distance_to_goal_m at the start
// and the end, reached and when, commands, faces entered).
//
// Untrusted input (any program may publish goal, path, robot_state and muscle_state): a goal,
// a path, a robot_state or a muscle_state with a number that is not finite (a NaN target or
// waypoint, a NaN pose) is
// dropped (the robot keeps its route and last command), counted, and reported as a
// component_status warning at the first of each topic.
class FlopRollLocomotion final : public runtime::Component {
 public:
  using Component::Component;

  // Readable from any thread while it runs.
  long commands_sent() const { return commands_.load(); }
  double last_state_time_s() const { return last_state_time_s_.load(); }
  bool reached() const { return reached_.load(); }
  // Goal, path, robot_state and muscle_state samples dropped as not finite.
  long dropped_samples() const {
    return dropped_goals_.total() + dropped_paths_.total() + dropped_states_.total() +
           dropped_muscles_.total();
  }

 private:
  void on_configure(runtime::Parameters& params) override;
  void on_finish() override;
  void on_state(const msg::RobotState& state);
  void on_muscles(const msg::MuscleState& muscles);
  void control(const msg::RobotState& state);
  void on_goal(const msg::Goal& goal);
  void on_path(const msg::Path& path);
  void route_to(coordination::locomotion::flop_roll::FlopRollRoute route);
  void publish(std::int64_t stamp_ns);
  // Whether `sample` is finite throughout; counts and (the first time) reports it when not.
  template <class Message>
  bool trusted(const Message& sample, DroppedSamples& dropped, const char* topic);
  void write_summary() const;

  std::shared_ptr<const coordination::locomotion::flop_roll::PooledFlopPolicy> policy_;
  std::optional<coordination::locomotion::flop_roll::FlopRollDriver> driver_;
  std::string policy_file_, summary_file_;
  std::uint32_t robot_id_ = 0;
  double tolerance_m_ = 1.0;
  bool follow_goal_ = true, follow_path_ = true;
  std::int64_t period_ns_ = 100'000'000;
  long last_instant_ = -1;
  std::int64_t last_stamp_ns_ = -1;
  std::vector<double> targets_;         // the last command (empty: none yet)
  std::vector<double> rest_lengths_m_;  // the newest muscle_state's (empty: none yet)
  InstantPairing pairing_;              // robot_state with the muscle_state of its instant
  std::uint32_t mask_ = 0;
  std::uint32_t actuated_ = 0;              // the policy's actuated muscles
  RobotTrack track_;                        // every state, in the order they come
  std::optional<double> start_distance_m_;  // to the route's last waypoint, when it was set
  std::atomic<long> commands_{0};
  std::atomic<double> last_state_time_s_{-1.0};
  std::atomic<bool> reached_{false};
  DroppedSamples dropped_goals_, dropped_paths_, dropped_states_, dropped_muscles_;
  runtime::Publisher<msg::MuscleCommand> out_;
};

}  // namespace icosa::components::locomotion
