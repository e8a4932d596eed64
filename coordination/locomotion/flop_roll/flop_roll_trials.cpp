#include "coordination/locomotion/flop_roll/flop_roll_trials.hpp"

#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>

#include "coordination/experiments/parallel_for.hpp"
#include "coordination/locomotion/learning_run.hpp"
#include "coordination/locomotion/openloop/openloop_playback.hpp"
#include "sim/config/config_error.hpp"
#include "sim/sensors/energy_meter.hpp"
#include "sim/world/terrain.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {

FlopRollTrialResult run_trial(const FlopRollPolicy& policy, const FlopRollTrial& trial,
                              double path_period_s) {
  sim::world::WorldSpec spec = trial.world;
  spec.threads = 1;
  sim::world::World world(spec);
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
  out.senses = trial.senses ? trial.senses(world) : nullptr;
  sim::sensors::EnergyMeter energy(spec.robots[0].model, sim::sensors::BatterySpec{});
  const long energy_every = std::max(1L, steps_of(world, 0.01));
  const auto hook = [&](long steps) {
    if (out.senses) out.senses->observe(world, steps);
    const bool metered = steps % energy_every == 0, checked = checks && steps > 0;
    const bool sampled = steps % every == 0;
    if (!metered && !checked && !sampled) return;
    const sim::world::RobotReading r = world.read(0);  // one reading for all of them
    if (metered) energy.observe(r);
    if (checked) checks->observe(r);
    if (!sampled) return;
    out.path.push_back(
        {r.time_s, r.centre_of_mass_m.x, r.centre_of_mass_m.y, r.centre_of_mass_m.z});
    for (const auto& m : r.muscles) {
      out.max_tension_n = std::max(out.max_tension_n, m.tension_n);
      tension_sum += m.tension_n;
      ++tension_count;
    }
  };
  out.result = play_flop_roll(world, {{pool, trial.route, trial.actuated, out.senses}},
                              steps_of(world, trial.time_s), policy.control_period_s, hook)[0];
  if (checks) out.checks = checks->result();
  out.motor_work_j = energy.motor_work_j();
  out.electrical_j = energy.electrical_j();
  out.battery_capacity_j = energy.capacity_j();
  out.mean_tension_n = tension_count ? tension_sum / static_cast<double>(tension_count) : 0.0;
  return out;
}

sim::geometry::Vec3 at(double distance_m, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return {distance_m * std::cos(a), distance_m * std::sin(a), 0.0};
}

FlopRollRoute toward(sim::geometry::Vec3 goal, double tolerance = 0.0) {
  return FlopRollRoute{{{goal, std::nullopt}}, tolerance};
}

// Trials on one base world, all muscles of the policy actuated unless a trial says otherwise.
class TrialSet {
 public:
  TrialSet(const sim::world::WorldSpec& base, const FlopRollPolicy& policy)
      : base_(base),
        all_(actuated_mask(policy.actuated_muscles, base.robots.at(0).model.muscles.size())) {}

  FlopRollTrial* add(std::string group, std::string name, double value, FlopRollRoute route) {
    FlopRollTrial t;
    t.group = std::move(group);
    t.name = std::move(name);
    t.value = value;
    t.world = base_;
    t.route = std::move(route);
    t.actuated = all_;
    trials_.push_back(std::move(t));
    return &trials_.back();
  }
  // Toward a goal 100 m straight ahead: far enough that no trial reaches it.
  FlopRollTrial* ahead(std::string group, std::string name, double value) {
    return add(std::move(group), std::move(name), value, toward(at(100.0, 0.0)));
  }
  const sim::world::WorldSpec& base() const { return base_; }
  std::uint32_t all() const { return all_; }
  std::vector<FlopRollTrial> take() { return std::move(trials_); }

 private:
  const sim::world::WorldSpec& base_;
  std::uint32_t all_;
  std::vector<FlopRollTrial> trials_;
};

void add_directions(TrialSet& set, double tolerance_m) {
  for (int k = 0; k < 12; ++k) {
    const double deg = 30.0 * k;
    set.add("directions", std::to_string(static_cast<int>(deg)) + " deg", deg,
            toward(at(20.0, deg), tolerance_m));
    set.add("directions_far", std::to_string(static_cast<int>(deg)) + " deg", deg,
            toward(at(100.0, deg)))
        ->check_physics = true;
  }
  set.add(
      "targets", "three targets, 20 s each", 0.0,
      FlopRollRoute{
          {{{15.0, 0.0, 0.0}, 20.0}, {{15.0, 15.0, 0.0}, 40.0}, {{0.0, 15.0, 0.0}, std::nullopt}},
          0.0});
}

// A trial on `terrain`, the robot set down on it as learning sets it down (its face against
// the ground under it).
void on_terrain(FlopRollTrial& trial, std::shared_ptr<const sim::world::Terrain> terrain) {
  trial.world.terrain = std::move(terrain);
  trial.world.robots[0] = learning_placement(trial.world.robots[0].model, *trial.world.terrain);
  trial.check_physics = true;
}

// A router's path: a staircase of 8 m legs, each waypoint passed within the tolerance.
void add_path(TrialSet& set, double tolerance_m) {
  set.add("path", "staircase of 8 m legs", 0.0,
          FlopRollRoute{{{{8.0, 0.0, 0.0}, std::nullopt},
                         {{8.0, 8.0, 0.0}, std::nullopt},
                         {{16.0, 8.0, 0.0}, std::nullopt},
                         {{16.0, 16.0, 0.0}, std::nullopt}},
                        tolerance_m});
}

void add_terrain(TrialSet& set) {
  set.ahead("terrain", "flat", 0.0)->check_physics = true;
  on_terrain(*set.ahead("terrain", "incline 20 % uphill", 0.20),
             std::make_shared<sim::world::InclineTerrain>(std::atan(0.20)));
  sim::world::HillsSpec hills;
  hills.max_grade_rad = std::atan(0.33);
  hills.extent_m = 100.0;
  hills.seed = 2;  // not the map config/experiments/chapter5/flop_roll_hills.yaml learns on
  on_terrain(*set.ahead("terrain", "hills up to 33 %", 0.33),
             std::make_shared<sim::world::HillsTerrain>(hills));
}

// Whether the gait is physical, not an artefact of this world: grippier ground (sliding
// harder) and half the step; and slower motors.
void add_checks(TrialSet& set) {
  auto* grippy = set.ahead("checks", "friction 1.5 / 1.2", 1.5);
  grippy->world.robots[0].model.contact.static_friction = 1.5;
  grippy->world.robots[0].model.contact.dynamic_friction = 1.2;
  grippy->check_physics = true;
  set.ahead("checks", "half step", set.base().step_s / 2)->world.step_s = set.base().step_s / 2;
  for (const double speed : {0.2, 0.1, 0.05, 0.02}) {
    set.ahead("motor_speed", std::to_string(speed).substr(0, 4) + " m/s", speed)
        ->world.robots[0]
        .model.motor.speed_m_s = speed;
  }
}

// Pushes, stopped motors and actuation noise.
void add_disturbances(TrialSet& set, std::size_t muscles, std::size_t runs) {
  auto* pushed = set.ahead("impulses", "two sideways pushes", 0.0);
  // About 2.5 m/s sideways for the 12 kg robot, at 20 s and 40 s, to either side.
  pushed->impulses = {{0, 20.0, {0.0, 30.0, 0.0}}, {0, 40.0, {0.0, -30.0, 0.0}}};
  set.ahead("impulses", "unpushed", 0.0);
  for (std::size_t m = 0; m < muscles; ++m) {
    if (!(set.all() & (1u << m))) continue;
    set.ahead("disabled", "muscle " + std::to_string(m) + " motor stopped", static_cast<double>(m))
        ->actuated = set.all() & ~(1u << m);
  }
  for (const double noise : {0.0, 10.0, 50.0, 100.0, 200.0}) {
    for (std::size_t run = 0; run < runs; ++run) {
      auto* t = set.ahead("noise",
                          std::to_string(static_cast<int>(noise)) + " % run " + std::to_string(run),
                          noise);
      t->world.actuation_noise_percent = noise;
      t->world.seed = set.base().seed + run;
    }
  }
}

}  // namespace

std::vector<FlopRollTrialResult> run_trials(
    const FlopRollPolicy& policy, const std::vector<FlopRollTrial>& trials, unsigned threads,
    double path_period_s, const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<FlopRollTrialResult> results(trials.size());
  std::atomic<std::size_t> done{0};
  std::mutex report;
  experiments::parallel_for(trials.size(), static_cast<int>(threads), [&](std::size_t i) {
    results[i] = run_trial(policy, trials[i], path_period_s);
    const std::size_t finished = ++done;
    if (progress) {
      std::lock_guard lock(report);
      progress(finished, trials.size());
    }
  });
  return results;
}

std::vector<FlopRollTrial> chapter5_trials(const sim::world::WorldSpec& base,
                                           const FlopRollPolicy& policy, std::size_t runs,
                                           double tolerance_m) {
  TrialSet set(base, policy);
  add_directions(set, tolerance_m);
  add_path(set, tolerance_m);
  add_terrain(set);
  add_checks(set);
  add_disturbances(set, base.robots.at(0).model.muscles.size(), runs);
  return set.take();
}

std::vector<FlopRollTrial> trials_in_groups(std::vector<FlopRollTrial> trials,
                                            const std::vector<std::string>& prefixes) {
  std::vector<FlopRollTrial> wanted;
  for (auto& t : trials) {
    bool in = prefixes.empty();
    for (const auto& g : prefixes) in = in || t.group.rfind(g, 0) == 0;
    if (in) wanted.push_back(std::move(t));
  }
  return wanted;
}

std::vector<FlopRollTrial> chapter5_trials_of(const std::string& policy_file,
                                              const FlopRollPolicy& policy, std::size_t runs,
                                              double tolerance_m,
                                              const std::vector<std::string>& prefixes,
                                              const std::string& model_overrides) {
  sim::model::TensegrityModel model = sim::world::load_model_by_name(policy.model);
  if (!model_overrides.empty()) {
    sim::model::apply_overrides(
        model, sim::config::YamlField::load_string(model_overrides, "--model-overrides"));
  }
  try {
    check_policy_fits(policy, model);
  } catch (const std::invalid_argument& error) {
    throw sim::config::ConfigError(policy_file + ": " + error.what());
  }
  sim::world::WorldSpec base;
  base.robots.push_back(learning_placement(model));
  std::vector<FlopRollTrial> trials =
      trials_in_groups(chapter5_trials(base, policy, runs, tolerance_m), prefixes);
  if (trials.empty()) throw sim::config::ConfigError("--group: no such trial group");
  return trials;
}

}  // namespace icosa::coordination::locomotion::flop_roll
