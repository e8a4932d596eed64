#include "apps/cli/sim_command.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "apps/cli/cli_common.hpp"
#include "apps/cli/sim_policy.hpp"
#include "apps/cli/trajectory_csv.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/config/config_error.hpp"
#include "sim/world/episode.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/reading_json.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::apps::cli {
namespace {

struct SimOptions {
  std::string world_file;
  std::string model = "superball";
  double height_m = 0.7;
  std::size_t face = 0;
  double time_s = 5.0;
  std::vector<std::string> rest_lengths;  // "13=0.5" or "all=0.8"
  bool no_gravity = false;
  std::string terrain = "flat";
  std::string out_dir = "runs/sim";
  double csv_period_s = 0.01;
  bool nodes = false;              // also write nodes.csv
  std::string policy;              // a policy file every robot plays (open loop, or flop and roll)
  std::vector<std::string> goals;  // "X,Y": flop and roll's route, in order
  double tolerance_m = 1.0;
  bool model_given = false;
  bool face_given = false;
};

sim::world::WorldSpec world_from(const SimOptions& options) {
  sim::world::WorldSpec spec;
  if (!options.world_file.empty()) {
    spec = sim::world::load_world(options.world_file);
  } else {
    sim::model::TensegrityModel model = sim::world::load_model_by_name(options.model);
    if (options.face >= model.hull_faces.size()) {
      throw sim::config::ConfigError("--face " + std::to_string(options.face) + ": model '" +
                                     model.name + "' has faces 0-" +
                                     std::to_string(model.hull_faces.size() - 1));
    }
    const auto orientation = sim::world::face_down_orientation(model, options.face);
    spec.robots.push_back(sim::world::RobotPlacement{
        std::move(model), sim::geometry::Vec3{0.0, 0.0, options.height_m}, orientation});
  }
  if (options.no_gravity) spec.gravity = false;
  if (options.terrain.rfind("incline:", 0) == 0) {
    const auto degrees = finite_number(options.terrain.substr(8));
    if (!degrees) {
      throw sim::config::ConfigError("--terrain '" + options.terrain + "': use incline:DEGREES");
    }
    spec.terrain = std::make_shared<sim::world::InclineTerrain>(*degrees * M_PI / 180.0);
  } else if (options.terrain != "flat") {
    throw sim::config::ConfigError("--terrain '" + options.terrain +
                                   "': use flat or incline:DEGREES");
  }
  return spec;
}

// "--rest-length 13=0.5" targets muscle 13 of every robot; "all=0.8" every muscle.
void apply_rest_lengths(const SimOptions& options, sim::world::World& world) {
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    const std::size_t muscles = world.spec().robots[r].model.muscles.size();
    std::vector<double> targets(muscles, 0.0);
    std::uint32_t mask = 0;
    for (const std::string& item : options.rest_lengths) {
      const auto equals = item.find('=');
      if (equals == std::string::npos) {
        throw sim::config::ConfigError("--rest-length '" + item +
                                       "': use MUSCLE=METRES or all=METRES");
      }
      const std::string which = item.substr(0, equals);
      const auto length = finite_number(item.substr(equals + 1));
      if (!length)
        throw sim::config::ConfigError("--rest-length '" + item +
                                       "': not a finite length in metres");
      const double value = *length;
      if (which == "all") {
        std::fill(targets.begin(), targets.end(), value);
        mask = muscles >= 32 ? 0xFFFFFFFFu : (1u << muscles) - 1;
        continue;
      }
      std::size_t index = 0;
      try {
        index = std::stoul(which);
      } catch (const std::exception&) {
        index = muscles;
      }
      if (index >= muscles) {
        throw sim::config::ConfigError("--rest-length '" + item + "': muscle must be 0-" +
                                       std::to_string(muscles - 1) + " or all");
      }
      targets[index] = value;
      mask |= 1u << index;
    }
    world.set_targets(r, targets, mask);
  }
}

// The step counts of one run: its length, and how often it samples, reports and controls.
struct SimSchedule {
  long steps, record_every, progress_every, control_every;
};

SimSchedule schedule_of(const SimOptions& options, const sim::world::World& world,
                        double control_period_s) {
  const double step_s = world.spec().step_s;
  return {static_cast<long>(std::llround(options.time_s / step_s)),
          std::max(1L, static_cast<long>(std::llround(options.csv_period_s / step_s))),
          static_cast<long>(std::llround(1.0 / step_s)),
          std::max(1L, static_cast<long>(std::llround(control_period_s / step_s)))};
}

// Without --world or --model, the robot the policy was learned on; without --face, the face
// the learner starts on: the first equilateral one.
void take_policy_defaults(const SimPolicy& policy, SimOptions& options) {
  if (options.world_file.empty() && !options.model_given) options.model = policy.model();
  if (!options.face_given) {
    options.face =
        sim::world::first_equilateral_face(sim::world::load_model_by_name(options.model));
  }
}

// Runs the whole episode: the policy's controllers at every control instant (the last one
// included, so final.json shows the policy's last decision), a sample every record period,
// progress on stderr once a simulated second.
std::vector<sim::world::EpisodeOutcome> run_steps(sim::world::World& world,
                                                  const SimSchedule& schedule, SimPolicy* policy,
                                                  TrajectoryCsv& csv, double time_s) {
  std::vector<sim::world::Controller*> controllers(world.robot_count(), nullptr);
  if (policy != nullptr) {
    for (std::size_t r = 0; r < controllers.size(); ++r) controllers[r] = policy->controller(r);
  }
  const auto start = std::chrono::steady_clock::now();
  const auto sample = [&](long i) {
    if (i % schedule.record_every == 0) csv.record(world);
    if (i > 0 && (i % schedule.progress_every == 0 || i == schedule.steps)) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      fmt::print(stderr, "\rsim {:.1f}/{:.1f} s  ({:.1f} robot-s per wall-s)", world.time_s(),
                 time_s, world.time_s() * static_cast<double>(world.robot_count()) / wall);
    }
  };
  const auto outcomes = sim::world::run_episode(
      world, controllers, {schedule.steps, schedule.control_every, true}, sample);
  fmt::print(stderr, "\n");
  return outcomes;
}

// final.json: every robot's reading at the end, its model, the distance its centre of mass
// moved and the policy's account of its route.
nlohmann::ordered_json final_state(const sim::world::World& world, const SimPolicy* policy,
                                   const std::vector<sim::world::EpisodeOutcome>& outcomes) {
  nlohmann::ordered_json state;
  state["time_s"] = world.time_s();
  state["gravity"] = world.spec().gravity;
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    auto robot = sim::world::to_json(world.read(r));
    robot["model"] = world.spec().robots[r].model.name;
    robot["distance_m"] = outcomes[r].distance_m;
    if (policy != nullptr) policy->describe(r, outcomes[r], robot);
    state["robots"].push_back(robot);
  }
  return state;
}

void write_sim_files(const std::filesystem::path& out, const nlohmann::ordered_json& state,
                     const TrajectoryCsv& csv) {
  sim::config::write_file_atomically(out / "final.json", state.dump(2) + "\n");
  sim::config::write_file_atomically(out / "trajectory.csv", csv.trajectory());
  if (csv.has_nodes()) {
    sim::config::write_file_atomically(out / "nodes.csv", csv.nodes());
    fmt::print("wrote {}, {} and {}\n", (out / "final.json").string(),
               (out / "trajectory.csv").string(), (out / "nodes.csv").string());
  } else {
    fmt::print("wrote {} and {}\n", (out / "final.json").string(),
               (out / "trajectory.csv").string());
  }
}

int run_sim(SimOptions options) {
  const auto policy = load_sim_policy(options.policy, {options.goals, options.tolerance_m});
  if (policy) take_policy_defaults(*policy, options);
  sim::world::World world(world_from(options));
  apply_rest_lengths(options, world);
  if (policy) policy->attach(world);
  TrajectoryCsv csv(world, options.nodes);
  const double control_period_s = policy ? policy->control_period_s() : 0.1;
  const auto outcomes = run_steps(world, schedule_of(options, world, control_period_s),
                                  policy.get(), csv, options.time_s);
  write_sim_files(options.out_dir, final_state(world, policy.get(), outcomes), csv);
  return world.any_infeasible() ? kExitFailure : kExitOk;
}

}  // namespace

void add_sim_command(CLI::App& app) {
  auto options = std::make_shared<SimOptions>();
  CLI::App* command = app.add_subcommand("sim",
                                         "Simulate a world (or one robot model) headless; write "
                                         "final state JSON and a trajectory CSV");
  command->add_option("--world", options->world_file, "world YAML file (see config/worlds/)");
  CLI::Option* model = command
                           ->add_option("--model", options->model,
                                        "robot model preset or file, when no --world (with "
                                        "--policy: the policy's model unless given)")
                           ->capture_default_str();
  command->add_option("--height", options->height_m, "start height of the centre [m], with --model")
      ->capture_default_str();
  CLI::Option* face =
      command
          ->add_option("--face", options->face,
                       "hull face turned down at the start, with --model (with --policy: the "
                       "first equilateral face, where `icosa learn roll` starts, unless given)")
          ->capture_default_str();
  command->add_option("--time", options->time_s, "simulated seconds")
      ->capture_default_str()
      ->check(positive());
  command->add_option("--rest-length", options->rest_lengths,
                      "motor target: MUSCLE=METRES or all=METRES (repeatable)");
  command->add_flag("--no-gravity", options->no_gravity,
                    "switch gravity off (e.g. a floating static shape)");
  command->add_option("--terrain", options->terrain, "flat or incline:DEGREES")
      ->capture_default_str();
  command->add_option("--out", options->out_dir, "output folder")->capture_default_str();
  command->add_option("--csv-period", options->csv_period_s, "trajectory sample period [s]")
      ->capture_default_str()
      ->check(positive());
  command->add_flag("--nodes", options->nodes,
                    "also write nodes.csv: at each trajectory sample, every rod end's position "
                    "[m] and contact flag (columns r<robot>_n<node>_x/_y/_z/_contact)");
  command->add_option("--policy", options->policy,
                      "a policy file (best_policy.yaml of `icosa learn roll`) every robot plays: "
                      "open loop (final.json reports each robot's distance_m) or flop_roll "
                      "(needs --goal; final.json adds distance_to_goal_m at the start and end)");
  command
      ->add_option("--goal", options->goals,
                   "X,Y [m]: where a flop_roll policy rolls; repeat for a path of waypoints, "
                   "each passed within --tolerance")
      ->allow_extra_args(false);
  command
      ->add_option("--tolerance", options->tolerance_m,
                   "[m] a goal is reached this close (horizontally); the robot then stops "
                   "(0: never)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->callback([options, model, face] {
    options->model_given = model->count() > 0;
    options->face_given = face->count() > 0;
    run_subcommand([&] { return run_sim(*options); });
  });
}

}  // namespace icosa::apps::cli
