#include "components/sensing/state_estimator_component.hpp"

#include <string>

#include "components/finite_sample.hpp"
#include "components/runtime/message_time.hpp"
#include "components/runtime/robot_ids_parameter.hpp"
#include "components/sensing/estimate_message.hpp"
#include "components/sensing/ground_truth_state.hpp"
#include "components/sensing/headless/estimator_setup.hpp"
#include "components/sensing/sensor_messages.hpp"
#include "sim/sensors/sensor_file.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::components::sensing {
namespace {

// Two seconds of 100 Hz samples: enough that a few lost ones do not read as 5 % missing.
constexpr double kHealthGraceS = 2.0;

estimation::StateEstimator make_estimator(const headless::EstimatorSetup& setup) {
  return estimation::StateEstimator(setup.model, setup.mountings, setup.config, setup.initial);
}

}  // namespace

void StateEstimatorComponent::on_configure(runtime::Parameters& params) {
  const std::vector<std::uint32_t> ids = runtime::read_robot_ids(params, "robot_ids", {0});
  robots_ = std::set<std::uint32_t>(ids.begin(), ids.end());
  const std::string source = params.get<std::string>(
      "source", mission_state() == runtime::StateSource::ground_truth ? "ground_truth" : "sensors");
  if (source != "ground_truth" && source != "sensors") {
    params.fields().child("source").fail("source is sensors or ground_truth, not '" + source + "'");
  }
  copy_truth_ = source == "ground_truth";
  // Its sensor settings are read (and checked) either way: `icosa run --state ground_truth`
  // runs a mission file written for estimates.
  configure_estimators(params, ids);
  out_ = create_publisher(runtime::topics::robot_state);
  if (copy_truth_) {
    create_subscription(runtime::topics::ground_truth,
                        [this](const msg::GroundTruth& truth) { on_truth(truth); });
    return;
  }
  create_subscription(runtime::topics::end_cap_sensors,
                      [this](const msg::EndCapSensors& s) { on_sample(s, end_cap_sample(s)); });
  create_subscription(runtime::topics::beacon_ranges,
                      [this](const msg::BeaconRanges& s) { on_sample(s, beacon_sample(s)); });
  create_subscription(runtime::topics::clock, [this](const msg::Clock& c) { on_clock(c); });
}

void StateEstimatorComponent::configure_estimators(runtime::Parameters& params,
                                                   const std::vector<std::uint32_t>& ids) {
  const bool switches = params.get<bool>("contact_switches", true);
  const auto file = params.get_input_file("world_file");
  if (file.empty() && copy_truth_ && !params.has("start_m")) return;  // nothing to estimate from
  if (file.empty()) {
    const auto model =
        sim::world::load_model_by_name(params.get<std::string>("model", "superball"));
    const auto start = params.get<std::vector<double>>("start_m", {});
    if (start.size() != 2 * ids.size()) {
      params.field("start_m").fail("start_m is [x, y] for each of the " +
                                   std::to_string(ids.size()) + " robots (or give a world_file)");
    }
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const headless::EstimatorSetup setup = headless::estimator_setup(
          model, sim::sensors::SensorSpec{}, start[2 * i], start[2 * i + 1], switches, 9.81);
      add_estimator(ids[i], setup);
    }
    return;
  }
  const sim::world::WorldSpec world = sim::world::load_world(file);
  const sim::sensors::SensorSpec sensors = sim::sensors::load_sensor_spec(file);
  const auto indices =
      params.get<std::vector<std::uint32_t>>("world_robots", {ids.begin(), ids.end()});
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::size_t index = i < indices.size() ? indices[i] : world.robots.size();
    if (indices.size() != ids.size() || index >= world.robots.size()) {
      params.field(params.has("world_robots") ? "world_robots" : "robot_ids")
          .fail("each robot id needs the index of its robot in " + file.string() + " (it has " +
                std::to_string(world.robots.size()) + "): set world_robots");
    }
    const sim::world::RobotPlacement& placement = world.robots[index];
    const headless::EstimatorSetup setup = headless::estimator_setup(
        placement.model, sensors, placement.position_m.x, placement.position_m.y, switches,
        world.gravity ? world.gravity_m_s2 : 0.0);
    add_estimator(ids[i], setup);
  }
}

template <class Message, class Sample>
void StateEstimatorComponent::on_sample(const Message& message, const Sample& sample) {
  const auto found = estimators_.find(message.robot_id());
  if (found == estimators_.end()) return;  // another estimator's robot
  if (all_finite(message)) {
    found->second.estimator.add(sample);
  } else if (dropped_.count(message.robot_id())) {
    report(runtime::StatusLevel::warning,
           "dropped a sensor sample for robot " + std::to_string(message.robot_id()) +
               " with a number that is not finite (NaN or infinity); later ones are dropped and "
               "counted silently");
  }
}

void StateEstimatorComponent::add_estimator(std::uint32_t id,
                                            const headless::EstimatorSetup& setup) {
  if (copy_truth_) return;  // the settings were read and checked; nothing is estimated
  estimators_.emplace(id, Robot{make_estimator(setup), std::nullopt, "", std::nullopt});
}

void StateEstimatorComponent::on_truth(const msg::GroundTruth& truth) {
  if (!robots_.count(truth.robot_id())) return;
  out_.publish(state_from_ground_truth(truth));
  ++published_;
}

void StateEstimatorComponent::on_clock(const msg::Clock& clock) {
  const double time_s = runtime::seconds_of(clock.sim_time());
  for (auto& [id, robot] : estimators_) publish_estimate(id, robot, time_s);
}

void StateEstimatorComponent::publish_estimate(std::uint32_t id, Robot& robot, double time_s) {
  const msg::Time stamp = runtime::to_message_time(runtime::from_seconds(time_s));
  if (robot.last && robot.last->stamp() == stamp) {
    out_.publish(*robot.last);  // the world is still at this instant: ours may have been lost
    return;
  }
  if (robot.last && runtime::seconds_of(robot.last->stamp()) > time_s) return;  // a stale clock
  const estimation::RobotEstimate estimate = robot.estimator.estimate_at(time_s);
  robot.last = state_message(id, estimate);
  robot.last->stamp(stamp);
  out_.publish(*robot.last);
  ++published_;
  // Health is judged once the sensors have had time to speak: before, every end cap is silent.
  if (!robot.first_s) robot.first_s = time_s;
  if (time_s - *robot.first_s < kHealthGraceS) return;
  std::string health = describe_health(estimate);
  if (health == robot.health) return;
  robot.health = std::move(health);
  report_health();
}

void StateEstimatorComponent::report_health() {
  std::string all;
  for (const auto& [id, robot] : estimators_) {
    if (robot.health.empty()) continue;
    all += (all.empty() ? "robot " : "; robot ") + std::to_string(id) + ": " + robot.health;
  }
  if (all.empty()) {
    report(runtime::StatusLevel::ok, "every sensor is fine");
  } else {
    report(runtime::StatusLevel::warning, "degraded sensors: " + all);
  }
}

}  // namespace icosa::components::sensing
