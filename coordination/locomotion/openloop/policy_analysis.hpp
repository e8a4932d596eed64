#pragma once

#include <string>
#include <vector>

#include "coordination/locomotion/openloop/openloop_player.hpp"
#include "coordination/locomotion/openloop/openloop_policy.hpp"
#include "coordination/locomotion/physical_checks.hpp"
#include "coordination/locomotion/team_runner.hpp"
#include "sim/world/world_spec.hpp"

// What a learned open-loop gait does inside the robot (dissertation 4.4-4.5, Figures 4.6,
// 4.7, 4.9) and how far it survives a changed world (5.3.5's noise, an incline). Every
// analysis plays the policy on the robot of a one-robot world spec from its start.
namespace icosa::coordination::locomotion::openloop {

struct MuscleProfile {
  double signal_min_m = 0.0, signal_max_m = 0.0, signal_mean_m = 0.0;  // Figure 4.6
  double mean_rest_length_m = 0.0, mean_length_m = 0.0;                // Figure 4.7a
  double mean_tension_n = 0.0, max_tension_n = 0.0;                    // Figure 4.7b
  double mean_motor_power_w = 0.0;  // tension x reel-in speed, 0 while letting out (4.7e)
};

struct TimelineSample {
  double time_s = 0.0;
  double mean_rest_length_m = 0.0, mean_length_m = 0.0;
  double mean_tension_n = 0.0, max_tension_n = 0.0;
  double kinetic_j = 0.0, elastic_j = 0.0;  // Figures 4.7c and 4.7d
  double motor_power_w = 0.0;               // all motors together
  double speed_m_s = 0.0;                   // of the centre of mass
};

struct PolicyAnalysis {
  TeamOutcome outcome;
  PhysicalChecks checks;
  std::vector<MuscleProfile> muscles;
  std::vector<TimelineSample> timeline;  // every sample_period_s, from 0
};

// One episode of `time_s`, sampled every `sample_period_s` (the muscle means are over every
// step, not only the samples).
PolicyAnalysis analyse_policy(const sim::world::WorldSpec& world, const OpenLoopPolicy& policy,
                              double time_s, double sample_period_s);

// How a muscle is disabled. The dissertation does not say; a stopped motor is the failure
// that leaves a robot able to roll (5.3.5: it still rolls 30-80 m/min with one muscle
// disabled), while a cut cable takes the icosahedron's single state of self-stress with it
// (every cable goes slack).
enum class MuscleFailure {
  motor_stopped,  // the cable stays, held at the rest length it started with
  cable_cut,      // the cable exerts no force
};

// Figure 4.9: outcome m is the episode with muscle m disabled from the start. All muscles at
// once: one robot per muscle in one world, not colliding.
std::vector<TeamOutcome> disabled_muscle_outcomes(
    const sim::world::WorldSpec& world, const OpenLoopPolicy& policy, double time_s,
    MuscleFailure disabled = MuscleFailure::motor_stopped);

struct RobustnessCondition {
  std::string name;            // "noise 10%", "incline 5% uphill", ...
  double noise_percent = 0.0;  // actuation noise (5.3.5)
  // Rise over run along the gait's flat-ground heading: > 0 climbs, < 0 descends.
  double incline_grade = 0.0;
  std::size_t runs = 1;  // robots, each with its own noise stream
  // The world's step when 0, else this one: a physical gait must not depend on it.
  double step_s = 0.0;
};

struct RobustnessResult {
  RobustnessCondition condition;
  std::vector<TeamOutcome> runs;
  double mean_m = 0.0, min_m = 0.0, max_m = 0.0;  // of score_m
  // On an incline: the robot is turned; this is the same turned robot on flat ground.
  double flat_same_turn_m = 0.0;
};

// The dissertation's checks at `runs` noise draws: flat, 10 % and 30 % noise, 5 % incline up
// and down (the robot turned so that its flat-ground heading points up or down the slope,
// with the same turn on flat ground as its pair); and the flat run at half the step.
std::vector<RobustnessCondition> standard_conditions(std::size_t runs);
std::vector<RobustnessResult> robustness(const sim::world::WorldSpec& world,
                                         const OpenLoopPolicy& policy, double time_s,
                                         const std::vector<RobustnessCondition>& conditions);

}  // namespace icosa::coordination::locomotion::openloop
