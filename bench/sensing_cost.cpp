// What sensing costs (issue 24), each against a baseline measured in the same run:
//  - the world's speed with the end caps' sensor models measuring every 10 ms against the
//    same world without them (N robots rolling by flop and roll, one thread);
//  - the state estimator's cost per robot update (one 10 ms instant: 12 end-cap samples and
//    an estimate), against the world's own cost of simulating that robot for those 10 ms;
//  - 24 robots' sensors and estimators at their rates on one core: wall seconds per second of
//    sim time, the physics excluded (real time when under 1).
//   build/bench/bench_sensing_cost --robots 24 --seconds 10 --out runs/sensing_cost.json
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>

#include "bench/bench_support.hpp"
#include "components/sensing/estimation/state_estimator.hpp"
#include "components/sensing/headless/estimator_setup.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_playback.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_policy.hpp"
#include "coordination/locomotion/learning_run.hpp"
#include "sim/sensors/noise_stream.hpp"
#include "sim/sensors/robot_sensors.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_file.hpp"

namespace {

using namespace icosa;
namespace flop_roll = coordination::locomotion::flop_roll;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// N robots 6 m apart in a row, each rolling toward its own goal 100 m ahead.
sim::world::WorldSpec row_of(const sim::model::TensegrityModel& model, int robots) {
  sim::world::WorldSpec spec;
  for (int r = 0; r < robots; ++r) {
    sim::world::RobotPlacement p = coordination::locomotion::learning_placement(model);
    p.position_m.y += 6.0 * r;
    spec.robots.push_back(p);
  }
  spec.robots_collide = false;
  return spec;
}

struct Timings {
  double world_s = 0.0, sensors_s = 0.0, estimators_s = 0.0;
  long instants = 0;
};

// Plays `seconds` of flop and roll; with `sense`, every 10 ms each robot's sensors measure and
// its estimator takes their samples and estimates.
Timings play(const flop_roll::FlopRollPolicy& policy, int robots, double seconds, bool sense) {
  const sim::model::TensegrityModel model = sim::world::load_model_by_name(policy.model);
  sim::world::World world(row_of(model, robots));
  world.reset();
  const sim::sensors::SensorSpec spec;
  std::vector<sim::sensors::RobotSensors> sensors;
  std::vector<components::sensing::estimation::StateEstimator> estimators;
  for (int r = 0; r < robots; ++r) {
    sensors.emplace_back(model, spec, sim::sensors::robot_sensor_seed(spec.seed, r));
    const auto setup =
        components::sensing::headless::estimator_setup(model, spec, 0.0, 6.0 * r, true, 9.81);
    estimators.emplace_back(setup.model, setup.mountings, setup.config, setup.initial);
  }
  std::vector<flop_roll::FlopRollRobot> players;
  const auto pool = std::make_shared<flop_roll::PooledFlopPolicy>(model, policy.lengths);
  for (int r = 0; r < robots; ++r) {
    players.push_back({pool, {{{{100.0, 6.0 * r, 0.0}, std::nullopt}}, 0.0}, 0xFFFFFFu, nullptr});
  }
  Timings t;
  const auto hook = [&](long steps) {
    if (!sense || steps % 10 != 0) return;
    ++t.instants;
    for (int r = 0; r < robots; ++r) {
      const auto measured = Clock::now();
      sensors[r].measure(world, r);
      auto samples = sensors[r].take_end_caps(world.time_s());
      t.sensors_s += seconds_since(measured);
      const auto estimated = Clock::now();
      for (const auto& s : samples) estimators[r].add(s);
      estimators[r].estimate_at(world.time_s());
      t.estimators_s += seconds_since(estimated);
    }
  };
  const auto start = Clock::now();
  flop_roll::play_flop_roll(world, players, sim::world::steps_of(world, seconds),
                            policy.control_period_s, hook);
  t.world_s = seconds_since(start) - t.sensors_s - t.estimators_s;
  return t;
}

int run(int argc, char** argv) {
  CLI::App app("What sensing costs: world speed with sensors on and off, estimator per update");
  std::string policy_file = "config/policies/flop_roll.yaml", out;
  int robots = 24;
  double seconds = 10.0;
  app.add_option("--policy", policy_file, "flop_roll policy the robots roll by")
      ->capture_default_str();
  app.add_option("--robots", robots, "robots in the world")->capture_default_str();
  app.add_option("--seconds", seconds, "sim time per measurement [s]")->capture_default_str();
  app.add_option("--out", out, "JSON report");
  CLI11_PARSE(app, argc, argv);
  bench::check_out_folder(out);
  const auto policy = flop_roll::load_flop_roll_policy(policy_file);
  const Timings off = play(policy, robots, seconds, false);
  const Timings on = play(policy, robots, seconds, true);
  const double robot_updates = static_cast<double>(on.instants) * robots;
  const double world_per_robot_instant_us = 1e6 * on.world_s / robot_updates;
  const double estimator_us = 1e6 * on.estimators_s / robot_updates;
  const double sensors_us = 1e6 * on.sensors_s / robot_updates;
  const double pipeline_per_sim_s = (on.sensors_s + on.estimators_s) / seconds;
  fmt::print("{} robots, {} s of sim time, one thread\n", robots, seconds);
  fmt::print("world without sensors  {:8.2f} s wall (baseline)\n", off.world_s);
  fmt::print("world with sensors     {:8.2f} s wall ({:.3f} x the baseline; physics {:.2f} s)\n",
             on.world_s + on.sensors_s + on.estimators_s,
             (on.world_s + on.sensors_s + on.estimators_s) / off.world_s, on.world_s);
  fmt::print(
      "per robot update (10 ms): sensors {:.1f} us, estimator {:.1f} us, physics {:.1f} us "
      "(estimator {:.3f} x physics)\n",
      sensors_us, estimator_us, world_per_robot_instant_us,
      estimator_us / world_per_robot_instant_us);
  fmt::print(
      "{} robots' sensors and estimators: {:.3f} s wall per s of sim time on one core "
      "({})\n",
      robots, pipeline_per_sim_s, pipeline_per_sim_s < 1.0 ? "real time" : "slower");
  if (out.empty()) return 0;
  bench::write_report(
      out, "sensing_cost", {{"robots", robots}, {"seconds", seconds}, {"policy", policy_file}},
      {{"world_without_sensors_s", off.world_s},
       {"world_with_sensors_s", on.world_s + on.sensors_s + on.estimators_s},
       {"ratio_with_over_without", (on.world_s + on.sensors_s + on.estimators_s) / off.world_s},
       {"sensors_us_per_robot_update", sensors_us},
       {"estimator_us_per_robot_update", estimator_us},
       {"physics_us_per_robot_update", world_per_robot_instant_us},
       {"sensing_wall_s_per_sim_s", pipeline_per_sim_s}});
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return icosa::bench::run_guarded([&] { return run(argc, argv); });
}
