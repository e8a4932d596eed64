#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "coordination/locomotion/flop_roll_driver.hpp"
#include "coordination/locomotion/openloop_playback.hpp"
#include "coordination/locomotion/team_runner.hpp"
#include "sim/world/world.hpp"

// Steps a world while its robots roll toward their goals by flop and roll: the one loop
// behind the learner's episodes, `icosa sim --policy --goal` and the chapter 5 analyses.
namespace icosa::locomotion {

struct FlopRollRobot {
  std::shared_ptr<const PooledFlopPolicy> policy;
  FlopRollRoute route;
  // The muscles commanded (the others keep their start rest length: passive, or a motor that
  // has stopped).
  std::uint32_t actuated = 0xFFFFFFu;
};

struct FlopRollResult {
  TeamOutcome outcome;  // score_m: the distance gained toward the last waypoint (0 if infeasible)
  double start_distance_to_goal_m = 0.0, end_distance_to_goal_m = 0.0;  // the last waypoint
  std::size_t waypoints_passed = 0;  // reached, or left when their time was up
  bool reached = false;              // the last waypoint, within the tolerance
  double reached_time_s = -1.0;      // when (-1: not reached)
  std::size_t faces_entered = 0;     // faces the robot rested on, the first landing included
};

// Plays `steps` steps from the world's current state; robot r is robots[r]. Every control
// period each robot's driver senses (contacts, orientation, position: what robot_state
// carries) and commands its targets; once its last waypoint is reached it is commanded the
// model's rest lengths and stays so (it stops).
std::vector<FlopRollResult> play_flop_roll(sim::World& world,
                                           const std::vector<FlopRollRobot>& robots, long steps,
                                           double control_period_s, const PlaybackHook& hook = {});

// One control instant of robot r: unless it has stopped, its driver senses the world's
// reading and the actuated muscles take the targets it commands.
void drive_robot(sim::World& world, std::size_t r, FlopRollDriver& driver, std::uint32_t actuated);

// What the controller senses of a reading.
FlopRollSensing sensing_of(const sim::RobotReading& reading);

}  // namespace icosa::locomotion
