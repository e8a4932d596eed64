#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "coordination/locomotion/flop_roll/cross_track.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_trials.hpp"

// What `icosa policy trials` reports of the chapter 5 trials (flop_roll_trials.hpp): the
// distance gained toward the goal per minute by trial group, the physical checks, the trials'
// and paths' CSV files and the gnuplot figures of the groups that ran. `trials[i]` gave
// `results[i]` everywhere.
namespace icosa::coordination::locomotion::flop_roll {

// (start - end distance to the goal) * 60 / trial time, over the trials of one group.
struct GroupGain {
  std::string group;
  std::size_t trials = 0;
  double mean_m_per_min = 0.0, min_m_per_min = 0.0, max_m_per_min = 0.0;
};

// One entry per group, by group name.
std::vector<GroupGain> gained_per_minute(const std::vector<FlopRollTrial>& trials,
                                         const std::vector<FlopRollTrialResult>& results);

// trials.csv: one row per trial (its route's outcome, tensions).
std::string trials_csv(const std::vector<FlopRollTrial>& trials,
                       const std::vector<FlopRollTrialResult>& results);
// paths.csv: every trial's centre of mass at each path sample.
std::string paths_csv(const std::vector<FlopRollTrial>& trials,
                      const std::vector<FlopRollTrialResult>& results);

// summary.json: {"policy_file", "gained_m_per_min": {group: {mean, min, max, trials}},
// "physical": {"<group>: <name>": checks}} (physical for the trials that checked physics).
nlohmann::ordered_json trials_summary(const std::string& policy_file,
                                      const std::vector<FlopRollTrial>& trials,
                                      const std::vector<FlopRollTrialResult>& results);

// trials.gp: one figure (or two) per group that ran (Figures 5.6, 5.7, 5.15, 5.17-5.21),
// drawn from trials.csv and paths.csv in its folder.
std::string trials_plot_script(const std::vector<FlopRollTrial>& trials);

// A group's cost per metre from start to end (sums over sums of distances), and the range on
// one charge of every end cap's battery.
struct GroupEnergy {
  double motor_work_j_per_m = 0.0, electrical_j_per_m = 0.0;
  double battery_capacity_j = 0.0, range_km = 0.0;
};

// The energy of `group`'s trials; none when they went nowhere.
std::optional<GroupEnergy> energy_of(const std::vector<FlopRollTrial>& trials,
                                     const std::vector<FlopRollTrialResult>& results,
                                     const std::string& group);

// How a path trial followed its route: the cross-track error of its centre of mass (every
// path sample until it reached the last waypoint, or to the end) from the polyline through
// its start and waypoints, and how far along it got.
struct PathFollowing {
  std::string name;
  CrossTrack cross_track;
  std::size_t waypoints = 0, waypoints_passed = 0;
  bool reached = false;
  double reached_time_s = -1.0;
};
std::vector<PathFollowing> path_following(const std::vector<FlopRollTrial>& trials,
                                          const std::vector<FlopRollTrialResult>& results);

struct TrialsReport {
  std::vector<GroupGain> gains;
  std::optional<GroupEnergy> energy;        // of directions_far, when it ran
  std::vector<PathFollowing> paths;         // of the path trials that ran
  std::optional<std::string> plot_problem;  // what went wrong drawing the figures, if anything
};

// Writes trials.csv, paths.csv, summary.json and trials.gp into `out` (which exists) and draws
// the figures when gnuplot is installed.
TrialsReport write_trials_report(const std::filesystem::path& out, const std::string& policy_file,
                                 const std::vector<FlopRollTrial>& trials,
                                 const std::vector<FlopRollTrialResult>& results);

}  // namespace icosa::coordination::locomotion::flop_roll
