#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "coordination/locomotion/flop_roll/flop_roll_driver.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_senses.hpp"
#include "coordination/locomotion/openloop/openloop_playback.hpp"
#include "coordination/locomotion/team_runner.hpp"
#include "sim/world/episode.hpp"
#include "sim/world/motor_work.hpp"
#include "sim/world/world.hpp"

// Flop-and-roll drivers in the episode loop (sim/world/episode.hpp): what the learner's
// episodes, `icosa sim --policy --goal` and the chapter 5 trials play.
namespace icosa::coordination::locomotion::flop_roll {

struct FlopRollRobot {
  std::shared_ptr<const PooledFlopPolicy> policy;
  FlopRollRoute route;
  // The muscles commanded (the others keep their start rest length: passive, or a motor that
  // has stopped).
  std::uint32_t actuated = 0xFFFFFFu;
  // What it senses by (nullptr: the world's truth, sensing_of a reading).
  std::shared_ptr<FlopRollSenses> senses;
};

// A robot's flop-and-roll driver as the loop's controller: at every control instant, unless
// it has stopped, the driver senses the robot (contacts, orientation, position: what
// robot_state carries) and the actuated muscles take the targets it commands. Its goal is the
// route's last waypoint.
class FlopRollPlayer : public sim::world::Controller {
 public:
  explicit FlopRollPlayer(const FlopRollRobot& robot);
  std::optional<sim::world::MotorCommand> control(const sim::world::ControlInstant& now) override;
  std::optional<sim::geometry::Vec3> goal_m() const override;
  const FlopRollDriver& driver() const { return driver_; }
  // The motors' positive work (reeling in under tension), J: the trapezoid rule over the
  // readings of its control instants (none once it has stopped: it holds still).
  double motor_work_j() const { return motor_work_.joules(); }

 private:
  FlopRollDriver driver_;
  sim::world::MotorWork motor_work_;
  std::uint32_t actuated_;
  std::shared_ptr<FlopRollSenses> senses_;
};

struct FlopRollResult {
  TeamOutcome outcome;  // score_m: the distance gained toward the last waypoint (0 if infeasible)
  double start_distance_to_goal_m = 0.0, end_distance_to_goal_m = 0.0;  // the last waypoint
  std::size_t waypoints_passed = 0;  // reached, or left when their time was up
  bool reached = false;              // the last waypoint, within the tolerance
  double reached_time_s = -1.0;      // when (-1: not reached)
  std::size_t faces_entered = 0;     // faces the robot rested on, the first landing included
  double motor_work_j = 0.0;         // FlopRollPlayer::motor_work_j
};

// Plays `steps` steps from the world's current state; robot r is robots[r], a control instant
// every control period. Once a robot's last waypoint is reached it is commanded the model's
// rest lengths and stays so (it stops).
std::vector<FlopRollResult> play_flop_roll(sim::world::World& world,
                                           const std::vector<FlopRollRobot>& robots, long steps,
                                           double control_period_s,
                                           const openloop::PlaybackHook& hook = {});

// What the controller senses of a reading.
FlopRollSensing sensing_of(const sim::world::RobotReading& reading);

}  // namespace icosa::coordination::locomotion::flop_roll
