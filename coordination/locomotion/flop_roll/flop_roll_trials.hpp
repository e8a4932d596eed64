#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "coordination/locomotion/flop_roll/flop_roll_playback.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_policy.hpp"
#include "coordination/locomotion/physical_checks.hpp"
#include "sim/world/world_spec.hpp"

// The experiments of dissertation 5.3.1-5.3.5 on a learned flop-and-roll policy: each a set of
// trials, one robot each (its own world: terrain, motor speed, noise, pushes), played in
// parallel, each trial's path and tensions recorded.
namespace icosa::coordination::locomotion::flop_roll {

struct FlopRollTrial {
  std::string group;            // "directions", "incline", ...
  std::string name;             // "30 deg", "20 % uphill", ...
  double value = 0.0;           // the varied quantity (angle, grade, speed, muscle, noise %)
  sim::world::WorldSpec world;  // one robot
  FlopRollRoute route;
  std::uint32_t actuated = 0xFFFFFFu;
  std::vector<sim::world::ScheduledImpulse> impulses;
  double time_s = 60.0;
  bool check_physics = false;    // PhysicalChecks over every step (a reading per step: slower)
  FlopRollSensesFactory senses;  // empty: the controller senses the world's truth
};

struct PathPoint {
  double time_s, x, y, z;
};

struct FlopRollTrialResult {
  FlopRollResult result;
  std::vector<PathPoint> path;                       // every path period, from 0
  double max_tension_n = 0.0, mean_tension_n = 0.0;  // over the path samples
  // What it cost (sim/sensors/energy_meter.hpp, every 10 ms): the motors' positive work and
  // the end caps' electrical draw, J.
  double motor_work_j = 0.0, electrical_j = 0.0, battery_capacity_j = 0.0;
  std::optional<PhysicalChecks> checks;    // when the trial asked for them
  std::shared_ptr<FlopRollSenses> senses;  // the trial's, when it had any
};

// Plays every trial (`threads` at a time, 0: all cores); results in the trials' order.
std::vector<FlopRollTrialResult> run_trials(
    const FlopRollPolicy& policy, const std::vector<FlopRollTrial>& trials, unsigned threads,
    double path_period_s = 0.25,
    const std::function<void(std::size_t done, std::size_t total)>& progress = {});

// The trial sets, on `base` (one robot where learning starts, on flat ground):
//   directions: goals 20 m away in 12 directions from the start heading (Figures 5.5-5.7),
//     reached within `tolerance_m`; and 100 m away, for the distance gained in 60 s.
//   targets: three targets, 20 s each (Figure 5.15).
//   path: a router's path, a staircase of four 8 m legs, each waypoint passed within
//     `tolerance_m` (its cross-track error: flop_roll_trials_report.hpp).
//   terrain: a 20 % incline, climbed; random hills up to 33 % (Figure 5.17).
//   motor_speed: 0.2 down to 0.02 m/s (Figure 5.18).
//   impulses: two sideways pushes (Figure 5.19).
//   checks: grippier ground (friction 1.5 / 1.2) and half the step: a physical gait keeps
//     rolling.
//   disabled: each muscle's motor stopped (Figure 5.20).
//   noise: actuation noise 0-200 %, `runs` draws each (Figure 5.21).
std::vector<FlopRollTrial> chapter5_trials(const sim::world::WorldSpec& base,
                                           const FlopRollPolicy& policy, std::size_t runs,
                                           double tolerance_m);

// chapter5_trials of `policy` (read from `policy_file`) on its model, `model_overrides`
// applied (YAML text as in world files, "" for none: another friction model, a motor limit),
// where learning starts, in the groups of `prefixes` (trials_in_groups). A
// config::ConfigError names the policy file when the policy does not fit its model,
// --model-overrides when they are wrong, and --group when no trial is in those groups.
std::vector<FlopRollTrial> chapter5_trials_of(const std::string& policy_file,
                                              const FlopRollPolicy& policy, std::size_t runs,
                                              double tolerance_m,
                                              const std::vector<std::string>& prefixes,
                                              const std::string& model_overrides = "");

// The trials whose group starts with one of `prefixes` ("dir" takes directions and
// directions_far), in their order; all of them when `prefixes` is empty.
std::vector<FlopRollTrial> trials_in_groups(std::vector<FlopRollTrial> trials,
                                            const std::vector<std::string>& prefixes);

}  // namespace icosa::coordination::locomotion::flop_roll
