#include "components/abstract_world/abstract_world_component.hpp"

#include <cmath>
#include <string>

#include "components/runtime/message_time.hpp"
#include "components/world/robot_ids.hpp"

namespace icosa::components::abstract_world {
namespace {

constexpr double kTickPeriodS = 0.005;  // wall time between stepping batches
// Sim time per batch: 50 ms as in the Simbody world, but at least 20 steps,
// so a fast (real_time_factor 0) run of this cheap world is not tick-bound.
constexpr double kMinBatchSimS = 0.05;
constexpr long kMinBatchSteps = 20;

}  // namespace

AbstractWorldComponent::~AbstractWorldComponent() = default;

void AbstractWorldComponent::on_configure(runtime::Parameters& params) {
  components::world::require_wall_clock(clock(), name());
  world_ = std::make_unique<sim::abstract::AbstractWorld>(read_abstract_world_spec(params));
  robot_ids_ = components::world::world_robot_ids(params, world_->size());
  index_of_ = components::world::index_robot_ids(robot_ids_);
  goals_.assign(world_->size(), Goal{});
  previous_heading_.resize(world_->size());
  const auto idle = params.get<std::string>("idle", "stop");
  if (idle != "stop" && idle != "roll") {
    params.field("idle").fail("must be 'stop' or 'roll', not '" + idle + "'");
  }
  roll_when_idle_ = idle == "roll";
  for (std::size_t i = 0; i < world_->size(); ++i) world_->stop(i, !roll_when_idle_);

  const double step_s = world_->spec().step_s;
  stepper_ = world::WorldStepper(
      params, step_s,
      world::WorldStreams{10.0, 10.0, 1e-3, 1e4, std::max(kMinBatchSimS, kMinBatchSteps * step_s)});

  clock_out_ = create_publisher(runtime::topics::clock);
  state_out_ = create_publisher(runtime::topics::ground_truth);
  create_subscription(runtime::topics::goal, [this](const msg::Goal& goal) { on_goal(goal); });
  create_timer(runtime::from_seconds(kTickPeriodS), [this] { tick(); });
}

void AbstractWorldComponent::on_activate() {
  stepper_.start();
  if (stepper_.steps() == 0) {
    for (std::size_t i = 0; i < world_->size(); ++i) {
      previous_heading_[i] = world_->robots()[i].heading_rad;
    }
    clock_out_.publish(
        components::world::clock_sample(world_->time_s(), stepper_.real_time_factor()));
    publish_states();
  }
}

void AbstractWorldComponent::on_goal(const msg::Goal& goal) {
  const auto found = index_of_.find(goal.robot_id());
  if (found == index_of_.end()) return;  // a robot of another world (or a real one)
  // Untrusted input: steering toward a NaN target makes the robot's own position NaN.
  if (!all_finite(goal)) {
    if (dropped_goals_.count(goal.robot_id())) {
      report(runtime::StatusLevel::warning,
             "dropped a goal for robot " + std::to_string(goal.robot_id()) +
                 " whose target or tolerance is not a finite number: it keeps its last goal "
                 "(later ones for it are dropped and counted silently)");
    }
    return;
  }
  goals_[found->second] =
      Goal{true, goal.target_m().x(), goal.target_m().y(), std::max(0.0, goal.tolerance_m())};
}

void AbstractWorldComponent::tick() {
  stepper_.tick([] { return true; }, [this](long taken) { step_and_publish(taken); });
}

void AbstractWorldComponent::step_and_publish(long taken) {
  const auto robots = world_->robots();
  for (std::size_t i = 0; i < world_->size(); ++i) {
    previous_heading_[i] = robots[i].heading_rad;
    const Goal& goal = goals_[i];
    if (!goal.set) continue;
    const bool arrived =
        std::hypot(goal.x_m - robots[i].x_m, goal.y_m - robots[i].y_m) <= goal.tolerance_m;
    world_->stop(i, arrived);
    if (!arrived) world_->steer_toward(i, goal.x_m, goal.y_m);
  }
  world_->step();
  if (stepper_.clock_due(taken)) {
    clock_out_.publish(
        components::world::clock_sample(world_->time_s(), stepper_.real_time_factor()));
  }
  if (stepper_.state_due(taken)) publish_states();
}

void AbstractWorldComponent::publish_states() {
  const msg::Time stamp = runtime::to_message_time(runtime::from_seconds(world_->time_s()));
  const double step_s = world_->spec().step_s;
  const auto robots = world_->robots();
  msg::GroundTruth state;  // rod ends, contacts and forces stay zero: no rods are simulated
  state.base_face(-1);
  state.stamp(stamp);
  for (std::size_t r = 0; r < world_->size(); ++r) {
    const sim::abstract::AbstractRobot& robot = robots[r];
    state.robot_id(robot_ids_[r]);
    state.body_pose().position_m().x(robot.x_m);
    state.body_pose().position_m().y(robot.y_m);
    state.body_pose().position_m().z(kAbstractRobotRadiusM);
    state.body_pose().orientation().w(std::cos(0.5 * robot.heading_rad));
    state.body_pose().orientation().x(0.0);
    state.body_pose().orientation().y(0.0);
    state.body_pose().orientation().z(std::sin(0.5 * robot.heading_rad));
    state.body_velocity().linear_m_s().x(world_->velocity_x_m_s(r));
    state.body_velocity().linear_m_s().y(world_->velocity_y_m_s(r));
    const double turned = stepper_.steps() == 0
                              ? 0.0
                              : sim::abstract::wrap_angle(robot.heading_rad - previous_heading_[r]);
    state.body_velocity().angular_rad_s().z(turned / step_s);
    state_out_.publish(state);
  }
}

}  // namespace icosa::components::abstract_world
