// The world's step loop and its state: shards of robots (shard.hpp, the
// Simbody part), robot-robot contact between steps, scheduled impulses, motor
// commands, readings. No Simbody here.
#include "sim/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

#include "sim/geometry/vec3_math.hpp"
#include "sim/world/muscle_motors.hpp"
#include "sim/world/robot_collisions.hpp"
#include "sim/world/robot_runtime.hpp"
#include "sim/world/shard.hpp"
#include "sim/world/step_pool.hpp"
#include "sim/world/world_reading.hpp"

namespace icosa::sim::world {
namespace {

// A robot's state at time 0: the models' rest lengths and targets, fresh
// motor noise from its freshly seeded generator, no anchors or pushes
// (its rods come from the shard).
RobotState initial_robot_state(const WorldSpec& spec, std::size_t r) {
  const model::TensegrityModel& model = spec.robots[r].model;
  RobotState robot;
  robot.noise_generator.seed(spec.seed * 1000003u + spec.noise_stream_offset + r);
  for (const model::MuscleSpec& muscle : model.muscles) {
    robot.rest_lengths_m.push_back(muscle.rest_length_m);
    robot.muscle_enabled.push_back(muscle.enabled);
  }
  robot.targets_m = robot.rest_lengths_m;
  robot.reel_speed_m_s.assign(model.muscles.size(), 0.0);
  robot.motor_noise.assign(model.muscles.size(), 0.0);
  for (std::size_t i = 0; i < robot.motor_noise.size(); ++i) {
    draw_motor_noise(robot, i, spec.actuation_noise_percent);
  }
  const std::size_t slots = model.nodes.size() + model.rods.size();
  robot.friction_anchors.assign(slots, FrictionAnchor{});
  robot.anchor_stations_m.assign(slots, geometry::Vec3{});
  robot.robot_pushes.assign(model.rods.size(), RodPush{});
  return robot;
}

}  // namespace

struct World::Impl {
  WorldSpec spec;
  std::vector<RobotRuntime> runtimes;                      // per world robot
  std::vector<std::pair<std::size_t, std::size_t>> where;  // robot -> (shard, slot)
  std::vector<std::unique_ptr<Shard>> shards;
  std::vector<ScheduledImpulse> impulses;
  std::uint64_t step_count = 0;
  std::unique_ptr<StepPool> pool;
  // Per robot, per rod: where the rods are at the start of the next step
  // (gathered by each shard at the end of its step), for robot-robot contact.
  std::vector<std::vector<RodKinematics>> kinematics;
  WorldState initial;

  explicit Impl(WorldSpec world_spec) : spec(std::move(world_spec)) {
    if (!(spec.step_s > 0.0)) throw std::invalid_argument("world step must be positive");
    const std::size_t robots = spec.robots.size();
    std::size_t thread_count =
        spec.threads == 0 ? std::thread::hardware_concurrency() : spec.threads;
    thread_count = std::max<std::size_t>(1, std::min(thread_count, robots));
    runtimes.resize(robots);
    where.resize(robots);
    // One Simbody system per thread, holding a contiguous block of robots.
    // Results do not depend on the split (robots that touch included): every
    // step's arithmetic is per rod, and the quaternions are normalised per rod
    // (System::projectQ's result differed in the last bit with system size).
    std::vector<std::vector<std::size_t>> blocks(thread_count);
    for (std::size_t r = 0; r < robots; ++r) {
      const std::size_t k = r * thread_count / robots;
      where[r] = {k, blocks[k].size()};
      blocks[k].push_back(r);
    }
    for (auto& block : blocks) shards.push_back(std::make_unique<Shard>(spec, block, runtimes));
    if (thread_count > 1) pool = std::make_unique<StepPool>(thread_count);
    initial.robots.resize(robots);
    for (std::size_t r = 0; r < robots; ++r) initial.robots[r] = initial_robot_state(spec, r);
    for (const auto& shard : shards) shard->save_rods(initial.robots);
    restore(initial);
  }

  double time() const { return static_cast<double>(step_count) * spec.step_s; }
  bool robots_can_touch() const { return spec.robots_collide && runtimes.size() > 1; }

  WorldState save() const {
    WorldState state;
    state.step_count = step_count;
    state.time_s = time();
    state.impulses = impulses;
    for (const RobotRuntime& runtime : runtimes) state.robots.push_back(runtime.state);
    for (const auto& shard : shards) shard->save_rods(state.robots);
    return state;
  }

  void restore(const WorldState& state) {
    check_state_fits(state, spec);
    step_count = state.step_count;
    impulses = state.impulses;
    for (std::size_t r = 0; r < runtimes.size(); ++r) {
      runtimes[r].state = state.robots[r];
      runtimes[r].state.rods.clear();  // the shard's Simbody state holds them
      runtimes[r].external_force_n = geometry::Vec3{};
    }
    for (const auto& shard : shards) shard->restore_rods(state.robots, time());
    kinematics.assign(runtimes.size(), {});
    if (robots_can_touch()) {
      for (const auto& shard : shards) shard->gather_kinematics(kinematics);
    }
  }

  void apply_impulses() {
    // The step's window [start, end) with `end` computed exactly as the next
    // step's start: `now + step_s` differs from it in the last bit at many
    // times (9 * 0.001 + 0.001 > 10 * 0.001), which applied an impulse twice.
    const double now = time();
    const double end = static_cast<double>(step_count + 1) * spec.step_s;
    for (auto& runtime : runtimes) runtime.external_force_n = geometry::Vec3{};
    for (const auto& impulse : impulses) {
      if (impulse.time_s >= now && impulse.time_s < end) {
        const geometry::Vec3& j = impulse.impulse_n_s;
        runtimes[impulse.robot].external_force_n +=
            geometry::Vec3{j.x / spec.step_s, j.y / spec.step_s, j.z / spec.step_s};
      }
    }
  }

  void step_shard(Shard& shard, double next_time) {
    shard.step(next_time);
    if (robots_can_touch()) shard.gather_kinematics(kinematics);
  }

  void step() {
    apply_impulses();
    const double next_time = static_cast<double>(step_count + 1) * spec.step_s;
    if (robots_can_touch()) collide_robots(spec, kinematics, runtimes);
    if (pool) {
      pool->run([&](std::size_t t) { step_shard(*shards[t], next_time); });  // a shard per thread
    } else {
      for (auto& shard : shards) step_shard(*shard, next_time);
    }
    ++step_count;
  }
};

World::World(WorldSpec spec) : impl_(std::make_unique<Impl>(std::move(spec))) {}
World::~World() = default;

void World::reset() { impl_->restore(impl_->initial); }
const WorldState& World::initial_state() const { return impl_->initial; }
WorldState World::save_state() const { return impl_->save(); }
void World::restore_state(const WorldState& state) { impl_->restore(state); }
void World::step() { impl_->step(); }

void World::advance(double seconds) {
  const auto steps = static_cast<std::uint64_t>(std::llround(seconds / impl_->spec.step_s));
  for (std::uint64_t i = 0; i < steps; ++i) impl_->step();
}

double World::time_s() const { return impl_->time(); }
std::size_t World::robot_count() const { return impl_->runtimes.size(); }
const WorldSpec& World::spec() const { return impl_->spec; }

const std::vector<double>& World::rest_lengths_m(std::size_t robot) const {
  return impl_->runtimes.at(robot).state.rest_lengths_m;
}

const std::vector<double>& World::targets_m(std::size_t robot) const {
  return impl_->runtimes.at(robot).state.targets_m;
}

void World::set_targets(std::size_t robot, const std::vector<double>& targets_m,
                        std::uint32_t mask) {
  RobotState& state = impl_->runtimes.at(robot).state;
  const model::MotorSpec& motor = impl_->spec.robots[robot].model.motor;
  const std::size_t count = std::min({state.targets_m.size(), targets_m.size(), std::size_t{32}});
  // std::clamp passes a NaN through, and one NaN target makes the next step unstable for
  // every robot of the world: refused whole, before any target changes.
  for (std::size_t i = 0; i < count; ++i) {
    if ((mask & (1u << i)) && !std::isfinite(targets_m[i])) {
      throw std::invalid_argument("robot " + std::to_string(robot) + ", muscle " +
                                  std::to_string(i) + ": the motor target " +
                                  std::to_string(targets_m[i]) + " is not a finite length");
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (mask & (1u << i)) {
      state.targets_m[i] =
          std::clamp(targets_m[i], motor.min_rest_length_m, motor.max_rest_length_m);
      // a new command: a new control period
      draw_motor_noise(state, i, impl_->spec.actuation_noise_percent);
    }
  }
}

void World::disable_muscle(std::size_t robot, std::size_t muscle) {
  impl_->runtimes.at(robot).state.muscle_enabled.at(muscle) = false;
}

void World::schedule_impulse(const ScheduledImpulse& impulse) {
  if (impulse.robot >= robot_count()) throw std::out_of_range("impulse for an unknown robot");
  impl_->impulses.push_back(impulse);
}

bool World::infeasible(std::size_t robot) const {
  return impl_->runtimes.at(robot).state.infeasible;
}

bool World::any_infeasible() const {
  return std::any_of(impl_->runtimes.begin(), impl_->runtimes.end(),
                     [](const RobotRuntime& r) { return r.state.infeasible; });
}

RobotReading World::read(std::size_t robot) const {
  const auto [shard, slot] = impl_->where.at(robot);
  RobotReading out;
  out.time_s = impl_->time();
  impl_->shards[shard]->read_motion(slot, out);
  read_contacts_and_muscles(impl_->spec.robots[robot].model, impl_->runtimes[robot], out);
  return out;
}

std::vector<RodState> World::rods(std::size_t robot) const {
  const auto [shard, slot] = impl_->where.at(robot);
  std::vector<RodState> out;
  impl_->shards[shard]->read_rods(slot, out);
  return out;
}

}  // namespace icosa::sim::world
