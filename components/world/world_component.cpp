#include "components/world/world_component.hpp"

#include <algorithm>
#include <cmath>

#include "components/runtime/message_time.hpp"
#include "components/runtime/participant.hpp"
#include "components/runtime/robot_ids_parameter.hpp"
#include "components/world/ground_truth_sample.hpp"
#include "components/world/robot_ids.hpp"
#include "components/world/sim_pacer.hpp"
#include "components/world/topic_limits.hpp"
#include "components/world/world_map_sample.hpp"
#include "sim/sensors/sensor_file.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::components::world {
namespace {

constexpr double kTickPeriodS = 0.005;  // wall time between stepping batches
constexpr double kMaxBatchSimS = 0.05;  // never step more per batch (keeps commands flowing)
constexpr auto kRepublishPeriod = std::chrono::milliseconds(50);  // lockstep: repeat states

}  // namespace

sim::world::WorldSpec default_world_spec() {
  sim::world::WorldSpec spec;
  sim::model::TensegrityModel model = sim::model::load_model_preset("superball");
  const auto orientation = sim::world::face_down_orientation(model, 0);
  spec.robots.push_back(
      sim::world::RobotPlacement{std::move(model), sim::geometry::Vec3{0, 0, 0.7}, orientation});
  return spec;
}

WorldComponent::~WorldComponent() = default;

std::vector<std::uint32_t> WorldComponent::keep_simulated_robots(runtime::Parameters& params,
                                                                 sim::world::WorldSpec& spec) {
  // simulate: which of the file's robots this world steps (a mission split over several
  // world processes gives each its share of one world file); their ids default to the indices.
  const auto simulate = params.get<std::vector<std::uint32_t>>("simulate", {});
  if (simulate.empty()) return {};
  std::vector<sim::world::RobotPlacement> kept;
  for (const std::uint32_t index : simulate) {
    if (index >= spec.robots.size()) {
      params.fields()
          .child("simulate")
          .fail("the world file has no robot " + std::to_string(index) + " (it has " +
                std::to_string(spec.robots.size()) + ")");
    }
    kept.push_back(spec.robots[index]);
  }
  spec.robots = std::move(kept);
  return simulate;
}

void WorldComponent::read_lockstep(runtime::Parameters& params, double step_s) {
  const auto lockstep = runtime::read_robot_ids(params, "lockstep_robot_ids");
  const double lockstep_period_s = params.get_in_range("lockstep_period_s", 0.1, 1e-6, 1e6);
  for (const std::uint32_t id : lockstep) {
    if (!index_of_.count(id)) {
      params.fields()
          .child("lockstep_robot_ids")
          .fail("robot_id " + std::to_string(id) + " is not one of this world's robot_ids");
    }
    lockstep_commanded_ns_[id] = -1;
  }
  if (!lockstep.empty()) {
    lockstep_every_steps_ = std::max(1L, std::lround(lockstep_period_s / step_s));
    if (std::abs(static_cast<double>(lockstep_every_steps_) * step_s - lockstep_period_s) >
        1e-9 * lockstep_period_s) {
      params.fields().child("lockstep_period_s").fail("must be a whole number of world steps");
    }
  }
}

void WorldComponent::read_external_robots(runtime::Parameters& params) {
  external_ids_ = runtime::read_robot_ids(params, "external_robot_ids");
  for (const std::uint32_t id : external_ids_) {
    if (index_of_.count(id)) {
      params.fields()
          .child("external_robot_ids")
          .fail("robot_id " + std::to_string(id) + " is one of this world's own robot_ids");
    }
  }
  if (!external_ids_.empty() && stepper_.real_time_factor() != 1.0) {
    params.fields()
        .child("real_time_factor")
        .fail(
            "must be 1 in a mission with external robots (external_robot_ids): they move on "
            "the wall clock, so the simulated ones must too");
  }
}

void WorldComponent::read_sensors(runtime::Parameters& params, const std::filesystem::path& file,
                                  const std::vector<std::uint32_t>& simulated) {
  if (!params.get<bool>("sensors", true)) return;
  std::vector<std::size_t> file_indices(simulated.begin(), simulated.end());
  if (file_indices.empty()) {
    for (std::size_t r = 0; r < world_->robot_count(); ++r) file_indices.push_back(r);
  }
  sensors_ = WorldSensors(
      *world_, file.empty() ? sim::sensors::SensorSpec{} : sim::sensors::load_sensor_spec(file),
      robot_ids_, file_indices);
  sensor_out_.end_caps = create_publisher(runtime::topics::end_cap_sensors);
  sensor_out_.batteries = create_publisher(runtime::topics::battery_state);
  sensor_out_.beacons = create_publisher(runtime::topics::beacon_ranges);
}

void WorldComponent::on_configure(runtime::Parameters& params) {
  require_wall_clock(clock(), name());
  const auto file = params.get_input_file("world_file");
  sim::world::WorldSpec spec = file.empty() ? default_world_spec() : sim::world::load_world(file);
  const std::vector<std::uint32_t> simulated = keep_simulated_robots(params, spec);
  const std::vector<std::uint32_t> ids = world_robot_ids(params, spec.robots.size(), simulated);
  check_models_fit_topics(
      spec, ids, params.has("world_file") ? params.fields().child("world_file") : params.fields());
  world_ = std::make_unique<sim::world::World>(std::move(spec));
  robot_ids_ = ids;
  index_of_ = index_robot_ids(robot_ids_);
  const double step_s = world_->spec().step_s;
  stepper_ = WorldStepper(params, step_s, WorldStreams{50.0, 100.0, 0.1, 1000.0, kMaxBatchSimS});
  read_lockstep(params, step_s);
  read_external_robots(params);
  follow_clock_ = params.get<bool>("follow_clock", false);
  read_sensors(params, file, simulated);

  clock_out_ = create_publisher(runtime::topics::clock);
  state_out_ = create_publisher(runtime::topics::ground_truth);
  muscles_out_ = create_publisher(runtime::topics::muscle_state);
  map_out_ = create_publisher(runtime::topics::world_map);
  create_subscription(runtime::topics::muscle_command,
                      [this](const msg::MuscleCommand& command) { on_command(command); });
  create_subscription(runtime::topics::ground_truth,
                      [this](const msg::GroundTruth& state, const runtime::SampleSource& source) {
                        on_state_seen(state, source);
                      });
  if (follow_clock_) {
    create_subscription(runtime::topics::clock, [this](const msg::Clock& clock) {
      followed_time_s_ = std::max(followed_time_s_, runtime::seconds_of(clock.sim_time()));
    });
  }
  create_timer(runtime::from_seconds(kTickPeriodS), [this] { tick(); });
}

void WorldComponent::on_state_seen(const msg::GroundTruth& state,
                                   const runtime::SampleSource& source) {
  const std::uint32_t id = state.robot_id();
  std::string problem;
  if (index_of_.count(id)) {
    if (source == state_out_.source()) return;
    problem = "this world simulates robot " + std::to_string(id) +
              ", and another writer publishes its ground_truth too";
  } else if (std::find(external_ids_.begin(), external_ids_.end(), id) != external_ids_.end()) {
    const auto [first, fresh] = external_sources_.try_emplace(id, source);
    if (fresh || first->second == source) return;
    problem = "external robot " + std::to_string(id) + "'s ground_truth comes from two writers";
  } else {
    return;  // a robot of another world: its world checks it
  }
  if (!conflicts_reported_.insert({id, source}).second) return;
  report(runtime::StatusLevel::error,
         "robot id conflict: " + problem + " (writer " + source.to_string() +
             "); two sources of one robot's state would be mixed by everyone reading it: "
             "give one of them another robot_id");
}

void WorldComponent::on_activate() {
  std::string ids;
  for (const std::uint32_t id : robot_ids_) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
  std::string external;
  for (const std::uint32_t id : external_ids_) {
    external += (external.empty() ? "" : ", ") + std::to_string(id);
  }
  report(runtime::StatusLevel::ok, "simulates robots " + ids +
                                       (external.empty() ? "" : "; external robots " + external) +
                                       (follow_clock_ ? "; follows the mission's clock" : ""));
  // Latched: a viewer or recorder that joins later still gets it.
  map_out_.publish(
      world_map_sample(participant().node_id() + "/" + name(), world_->spec(), robot_ids_));
  stepper_.start();
  if (stepper_.steps() == 0) {
    if (sensors_.enabled()) sensors_.measure_and_publish(*world_, sensor_out_);
    publish_states();
    publish_clock();
  }
}

void WorldComponent::on_command(const msg::MuscleCommand& command) {
  const auto found = index_of_.find(command.robot_id());
  if (found == index_of_.end()) return;  // a robot of another world (or a real one)
  if (!all_finite(command)) {
    if (dropped_commands_.count(command.robot_id())) {
      report(runtime::StatusLevel::warning,
             "dropped a muscle_command for robot " + std::to_string(command.robot_id()) +
                 " with a target that is not a finite number (NaN or infinity): the robot "
                 "keeps its last targets (later ones for it are dropped and counted silently)");
    }
    return;
  }
  if (!model_fits(command, found->second)) return;
  if (const auto locked = lockstep_commanded_ns_.find(command.robot_id());
      locked != lockstep_commanded_ns_.end()) {
    const std::int64_t stamp = runtime::from_message_time(command.stamp()).count();
    if (stamp <= locked->second) return;  // a resent duplicate (or stale)
    locked->second = stamp;
  }
  const auto& targets = command.target_rest_lengths_m();
  world_->set_targets(found->second, std::vector<double>(targets.begin(), targets.end()),
                      command.active_mask());
}

bool WorldComponent::model_fits(const msg::MuscleCommand& command, std::size_t robot) {
  const std::string said = command.model().to_string();
  const std::string& model = world_->spec().robots[robot].model.name;
  if (said.empty() || said == model) return true;
  // Another model's rest lengths drive this robot's muscles wrong: one error per robot.
  if (mismatched_commands_.count(command.robot_id())) {
    report(runtime::StatusLevel::error,
           "dropped muscle_command for robot " + std::to_string(command.robot_id()) +
               ": it was made for model " + said + ", the robot is " + model +
               " (check the locomotion's policy file: its model must be the robot's)");
  }
  return false;
}

void WorldComponent::tick() {
  const auto ready = [this] { return lockstep_ready(); };
  const auto step = [this](long taken) { step_and_publish(taken); };
  if (follow_clock_) {
    stepper_.tick_to(followed_time_s_, ready, step);
  } else {
    stepper_.tick(ready, step);
  }
}

bool WorldComponent::lockstep_ready() {
  if (lockstep_every_steps_ == 0 || stepper_.steps() % lockstep_every_steps_ != 0) return true;
  const std::int64_t now_ns = runtime::from_seconds(world_->time_s()).count();
  bool ready = true;
  for (const auto& [id, stamp] : lockstep_commanded_ns_) ready = ready && stamp >= now_ns;
  if (ready) {
    waiting_ = false;
    return true;
  }
  // Say where we are again for whoever joined late or lost a sample, but not at every tick:
  // a flood of repeats (and the controllers' resent commands) only delays the answer.
  const auto wall = std::chrono::steady_clock::now();
  if (wall - states_published_at_ > kRepublishPeriod) {
    publish_clock();
    publish_states();
  }
  if (!waiting_) {
    waiting_ = true;
    waiting_since_ = wall;
  } else if (!warned_ && wall - waiting_since_ > std::chrono::seconds(5)) {
    warned_ = true;
    std::string missing;
    for (const auto& [id, stamp] : lockstep_commanded_ns_) {
      if (stamp < now_ns) missing += (missing.empty() ? "" : ", ") + std::to_string(id);
    }
    log("lockstep: waited 5 s for the muscle_command of t = " + std::to_string(world_->time_s()) +
        " s from robot " + missing + " (is its controller running?)");
  }
  return false;
}

// The sensors first and the clock last: a state estimator that estimates at each clock
// instant then has that instant's samples (those without latency).
void WorldComponent::step_and_publish(long taken) {
  world_->step();
  if (sensors_.due(taken)) sensors_.measure_and_publish(*world_, sensor_out_);
  if (stepper_.state_due(taken)) publish_states();
  if (stepper_.clock_due(taken)) publish_clock();
}

void WorldComponent::publish_clock() {
  if (follow_clock_) return;  // another world is the clock source
  clock_out_.publish(clock_sample(world_->time_s(), stepper_.real_time_factor()));
}

void WorldComponent::publish_states() {
  states_published_at_ = std::chrono::steady_clock::now();
  const msg::Time stamp = runtime::to_message_time(runtime::from_seconds(world_->time_s()));
  for (std::size_t r = 0; r < world_->robot_count(); ++r) {
    const sim::world::RobotReading reading = world_->read(r);
    state_out_.publish(ground_truth_sample(reading, robot_ids_[r], stamp));
    muscles_out_.publish(muscle_state_sample(reading, robot_ids_[r], stamp));
  }
}

}  // namespace icosa::components::world
