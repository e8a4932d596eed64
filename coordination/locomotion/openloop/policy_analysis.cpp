#include "coordination/locomotion/openloop/policy_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "coordination/locomotion/openloop/openloop_playback.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/terrain.hpp"
#include "sim/world/world.hpp"

namespace icosa::coordination::locomotion::openloop {
namespace {

OpenLoopPlayer player_of(const OpenLoopPolicy& policy) {
  return OpenLoopPlayer(policy.signals, policy.control_period_s);
}

// `count` copies of the world's one robot, at the same start, not colliding: independent
// episodes stepped together (each exactly as it would run alone).
sim::world::WorldSpec copies(sim::world::WorldSpec world, std::size_t count) {
  if (world.robots.size() != 1) {
    throw std::invalid_argument("policy analysis: the world must hold one robot, not " +
                                std::to_string(world.robots.size()));
  }
  world.robots.assign(count, world.robots[0]);
  world.robots_collide = false;
  world.threads = 0;
  return world;
}

double heading_rad(const sim::world::World& world, const std::vector<sim::geometry::Vec3>& start,
                   std::size_t r) {
  const sim::geometry::Vec3 end = world.read(r).centre_of_mass_m;
  return std::atan2(end.y - start[r].y, end.x - start[r].x);
}

}  // namespace

PolicyAnalysis analyse_policy(const sim::world::WorldSpec& spec, const OpenLoopPolicy& policy,
                              double time_s, double sample_period_s) {
  check_policy_fits(policy, spec.robots.at(0).model);
  sim::world::World world(copies(spec, 1));
  const std::size_t muscles = policy.signals.size();
  PolicyAnalysis analysis;
  analysis.muscles.resize(muscles);
  for (std::size_t m = 0; m < muscles; ++m) {
    const auto& y = policy.signals[m].preferred_m;
    analysis.muscles[m].signal_min_m = *std::min_element(y.begin(), y.end());
    analysis.muscles[m].signal_max_m = *std::max_element(y.begin(), y.end());
    analysis.muscles[m].signal_mean_m =
        std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
  }
  const long sample_every = std::max(1L, steps_of(world, sample_period_s));
  const sim::model::TensegrityModel& model = world.spec().robots[0].model;
  PhysicalCheckRecorder checks(model, *world.spec().terrain, world.spec().step_s, world.read(0));
  long accumulated = 0;
  const auto hook = [&](long steps_done) {
    const sim::world::RobotReading s = world.read(0);
    if (steps_done > 0) checks.observe(s);
    TimelineSample sample;
    for (std::size_t m = 0; m < muscles; ++m) {
      const sim::world::MuscleReading& muscle = s.muscles[m];
      MuscleProfile& p = analysis.muscles[m];
      const double power = std::max(0.0, muscle.motor_power_w);
      if (steps_done > 0) {  // means over the steps taken
        p.mean_rest_length_m += muscle.rest_length_m;
        p.mean_length_m += muscle.length_m;
        p.mean_tension_n += muscle.tension_n;
        p.mean_motor_power_w += power;
      }
      p.max_tension_n = std::max(p.max_tension_n, muscle.tension_n);
      sample.mean_rest_length_m += muscle.rest_length_m / static_cast<double>(muscles);
      sample.mean_length_m += muscle.length_m / static_cast<double>(muscles);
      sample.mean_tension_n += muscle.tension_n / static_cast<double>(muscles);
      sample.max_tension_n = std::max(sample.max_tension_n, muscle.tension_n);
      sample.motor_power_w += power;
    }
    if (steps_done > 0) ++accumulated;
    if (steps_done % sample_every != 0) return;
    sample.time_s = s.time_s;
    sample.kinetic_j = s.kinetic_energy_j;
    sample.elastic_j = s.elastic_energy_j;
    sample.speed_m_s = std::hypot(s.velocity_m_s.x, s.velocity_m_s.y, s.velocity_m_s.z);
    analysis.timeline.push_back(sample);
  };
  analysis.outcome = play_open_loop(world, {player_of(policy)}, steps_of(world, time_s), hook)[0];
  analysis.checks = checks.result();
  for (MuscleProfile& p : analysis.muscles) {
    const double n = static_cast<double>(std::max(1L, accumulated));
    p.mean_rest_length_m /= n;
    p.mean_length_m /= n;
    p.mean_tension_n /= n;
    p.mean_motor_power_w /= n;
  }
  return analysis;
}

std::vector<TeamOutcome> disabled_muscle_outcomes(const sim::world::WorldSpec& spec,
                                                  const OpenLoopPolicy& policy, double time_s,
                                                  MuscleFailure disabled) {
  check_policy_fits(policy, spec.robots.at(0).model);
  const std::size_t muscles = policy.signals.size();
  const sim::model::TensegrityModel& model = spec.robots.at(0).model;
  sim::world::World world(copies(spec, muscles));
  std::vector<OpenLoopPlayer> players;
  for (std::size_t m = 0; m < muscles; ++m) {
    if (disabled == MuscleFailure::cable_cut) world.disable_muscle(m, m);
    // A failed motor holds the cable at the rest length it started with.
    std::vector<PeriodicSignal> signals = policy.signals;
    signals[m].preferred_m.assign(1, model.muscles[m].rest_length_m);
    players.emplace_back(disabled == MuscleFailure::motor_stopped ? signals : policy.signals,
                         policy.control_period_s);
  }
  return play_open_loop(world, players, steps_of(world, time_s));
}

std::vector<RobustnessCondition> standard_conditions(std::size_t runs) {
  return {{"flat", 0.0, 0.0, 1},
          {"noise 10%", 10.0, 0.0, runs},
          {"noise 30%", 30.0, 0.0, runs},
          {"incline 5% uphill", 0.0, 0.05, 1},
          {"incline 5% downhill", 0.0, -0.05, 1},
          {"half step", 0.0, 0.0, 1, 0.0005}};
}

std::vector<RobustnessResult> robustness(const sim::world::WorldSpec& spec,
                                         const OpenLoopPolicy& policy, double time_s,
                                         const std::vector<RobustnessCondition>& conditions) {
  check_policy_fits(policy, spec.robots.at(0).model);
  const OpenLoopPlayer player = player_of(policy);
  // The gait's heading on flat ground, to point it up or down a slope.
  double heading = 0.0;
  {
    sim::world::World flat(copies(spec, 1));
    const std::vector<sim::geometry::Vec3> start{flat.read(0).centre_of_mass_m};
    play_open_loop(flat, {player}, steps_of(flat, time_s));
    heading = heading_rad(flat, start, 0);
  }
  std::vector<RobustnessResult> results;
  for (const RobustnessCondition& condition : conditions) {
    RobustnessResult result;
    result.condition = condition;
    sim::world::WorldSpec world = copies(spec, std::max<std::size_t>(1, condition.runs));
    world.actuation_noise_percent = condition.noise_percent;
    if (condition.step_s > 0.0) world.step_s = condition.step_s;
    if (condition.incline_grade != 0.0) {
      // The incline rises along +x: turn the gait's heading to +x (up) or -x (down).
      const double target = condition.incline_grade > 0.0 ? 0.0 : M_PI;
      for (auto& robot : world.robots) {
        robot.orientation = sim::world::with_yaw(robot.orientation, target - heading);
      }
      sim::world::World flat_turned(world);
      result.flat_same_turn_m =
          play_open_loop(flat_turned, {player}, steps_of(flat_turned, time_s))[0].score_m;
      world.terrain = std::make_shared<sim::world::InclineTerrain>(
          std::atan(std::abs(condition.incline_grade)));
    }
    sim::world::World w(std::move(world));
    result.runs = play_open_loop(w, {player}, steps_of(w, time_s));
    result.min_m = result.max_m = result.runs[0].score_m;
    for (const TeamOutcome& o : result.runs) {
      result.mean_m += o.score_m / static_cast<double>(result.runs.size());
      result.min_m = std::min(result.min_m, o.score_m);
      result.max_m = std::max(result.max_m, o.score_m);
    }
    results.push_back(std::move(result));
  }
  return results;
}

}  // namespace icosa::coordination::locomotion::openloop
