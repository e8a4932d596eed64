#include "coordination/locomotion/flop_roll_trials.hpp"

#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <thread>

#include "coordination/locomotion/openloop_playback.hpp"
#include "sim/world/terrain.hpp"
#include "sim/world/world.hpp"

namespace icosa::locomotion {
namespace {

FlopRollTrialResult run_trial(const FlopRollPolicy& policy, const FlopRollTrial& trial,
                              double path_period_s) {
  sim::WorldSpec spec = trial.world;
  spec.threads = 1;
  sim::World world(spec);
  world.reset();
  for (const auto& impulse : trial.impulses) world.schedule_impulse(impulse);
  const auto pool = std::make_shared<PooledFlopPolicy>(spec.robots.at(0).model, policy.lengths);
  FlopRollTrialResult out;
  const long every = std::max(1L, steps_of(world, path_period_s));
  double tension_sum = 0.0;
  long tension_count = 0;
  std::optional<PhysicalCheckRecorder> checks;
  if (trial.check_physics) {
    checks.emplace(spec.robots[0].model, *spec.terrain, spec.step_s, world.read(0));
  }
  const auto hook = [&](long steps) {
    if (checks && steps > 0) checks->observe(world.read(0));
    if (steps % every != 0) return;
    const sim::RobotReading r = world.read(0);
    out.path.push_back(
        {r.time_s, r.centre_of_mass_m.x, r.centre_of_mass_m.y, r.centre_of_mass_m.z});
    for (const auto& m : r.muscles) {
      out.max_tension_n = std::max(out.max_tension_n, m.tension_n);
      tension_sum += m.tension_n;
      ++tension_count;
    }
  };
  out.result = play_flop_roll(world, {{pool, trial.route, trial.actuated}},
                              steps_of(world, trial.time_s), policy.control_period_s, hook)[0];
  if (checks) out.checks = checks->result();
  out.mean_tension_n = tension_count ? tension_sum / static_cast<double>(tension_count) : 0.0;
  return out;
}

sim::Vec3 at(double distance_m, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return {distance_m * std::cos(a), distance_m * std::sin(a), 0.0};
}

}  // namespace

std::vector<FlopRollTrialResult> run_trials(
    const FlopRollPolicy& policy, const std::vector<FlopRollTrial>& trials, unsigned threads,
    double path_period_s, const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<FlopRollTrialResult> results(trials.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex report;
  const unsigned workers =
      std::max(1u, std::min<unsigned>(threads ? threads : std::thread::hardware_concurrency(),
                                      static_cast<unsigned>(trials.size())));
  std::vector<std::thread> pool;
  std::exception_ptr failure;
  for (unsigned w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (std::size_t i; (i = next++) < trials.size();) {
        try {
          results[i] = run_trial(policy, trials[i], path_period_s);
        } catch (...) {
          std::lock_guard lock(report);
          if (!failure) failure = std::current_exception();
        }
        const std::size_t finished = ++done;
        if (progress) {
          std::lock_guard lock(report);
          progress(finished, trials.size());
        }
      }
    });
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

std::vector<FlopRollTrial> chapter5_trials(const sim::WorldSpec& base, const FlopRollPolicy& policy,
                                           std::size_t runs, double tolerance_m) {
  const sim::TensegrityModel& model = base.robots.at(0).model;
  const std::uint32_t all = actuated_mask(policy.actuated_muscles, model.muscles.size());
  std::vector<FlopRollTrial> trials;
  const auto add = [&](std::string group, std::string name, double value, FlopRollRoute route) {
    FlopRollTrial t;
    t.group = std::move(group);
    t.name = std::move(name);
    t.value = value;
    t.world = base;
    t.route = std::move(route);
    t.actuated = all;
    trials.push_back(std::move(t));
    return &trials.back();
  };
  const auto toward = [](sim::Vec3 goal, double tolerance = 0.0) {
    return FlopRollRoute{{{goal, std::nullopt}}, tolerance};
  };
  for (int k = 0; k < 12; ++k) {
    const double deg = 30.0 * k;
    add("directions", std::to_string(static_cast<int>(deg)) + " deg", deg,
        toward(at(20.0, deg), tolerance_m));
    add("directions_far", std::to_string(static_cast<int>(deg)) + " deg", deg,
        toward(at(100.0, deg)))
        ->check_physics = true;
  }
  add("targets", "three targets, 20 s each", 0.0,
      FlopRollRoute{
          {{{15.0, 0.0, 0.0}, 20.0}, {{15.0, 15.0, 0.0}, 40.0}, {{0.0, 15.0, 0.0}, std::nullopt}},
          0.0});
  add("terrain", "flat", 0.0, toward(at(100.0, 0.0)))->check_physics = true;
  auto* incline = add("terrain", "incline 20 % uphill", 0.20, toward(at(100.0, 0.0)));
  incline->world.terrain = std::make_shared<sim::InclineTerrain>(std::atan(0.20));
  incline->check_physics = true;
  sim::HillsSpec hills;
  hills.max_grade_rad = std::atan(0.33);
  hills.extent_m = 100.0;
  hills.seed = 2;  // not the map config/experiments/chapter5/flop_roll_hills.yaml learns on
  auto* hilly = add("terrain", "hills up to 33 %", 0.33, toward(at(100.0, 0.0)));
  hilly->world.terrain = std::make_shared<sim::HillsTerrain>(hills);
  // The start stands on the hills as it stands on flat ground.
  hilly->world.robots[0].position_m.z += hilly->world.terrain->height(0.0, 0.0);
  hilly->check_physics = true;
  // Whether the gait is physical, not an artefact of this world: grippier ground (sliding
  // harder) and half the step.
  auto* grippy = add("checks", "friction 1.5 / 1.2", 1.5, toward(at(100.0, 0.0)));
  grippy->world.robots[0].model.contact.static_friction = 1.5;
  grippy->world.robots[0].model.contact.dynamic_friction = 1.2;
  grippy->check_physics = true;
  add("checks", "half step", base.step_s / 2, toward(at(100.0, 0.0)))->world.step_s =
      base.step_s / 2;
  for (const double speed : {0.2, 0.1, 0.05, 0.02}) {
    add("motor_speed", std::to_string(speed).substr(0, 4) + " m/s", speed, toward(at(100.0, 0.0)))
        ->world.robots[0]
        .model.motor.speed_m_s = speed;
  }
  auto* pushed = add("impulses", "two sideways pushes", 0.0, toward(at(100.0, 0.0)));
  // About 2.5 m/s sideways for the 12 kg robot, at 20 s and 40 s, to either side.
  pushed->impulses = {{0, 20.0, {0.0, 30.0, 0.0}}, {0, 40.0, {0.0, -30.0, 0.0}}};
  add("impulses", "unpushed", 0.0, toward(at(100.0, 0.0)));
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    if (!(all & (1u << m))) continue;
    add("disabled", "muscle " + std::to_string(m) + " motor stopped", static_cast<double>(m),
        toward(at(100.0, 0.0)))
        ->actuated = all & ~(1u << m);
  }
  for (const double noise : {0.0, 10.0, 50.0, 100.0, 200.0}) {
    for (std::size_t run = 0; run < runs; ++run) {
      auto* t =
          add("noise", std::to_string(static_cast<int>(noise)) + " % run " + std::to_string(run),
              noise, toward(at(100.0, 0.0)));
      t->world.actuation_noise_percent = noise;
      t->world.seed = base.seed + run;
    }
  }
  return trials;
}

}  // namespace icosa::locomotion
