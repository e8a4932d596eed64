#include "components/coordinator/helm_coordinator.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "components/runtime/message_time.hpp"
#include "coordination/rolling/helm_policy.hpp"

namespace icosa::components {
namespace {

using runtime::seconds_of;

constexpr double kTimeEpsilonS = 1e-9;

}  // namespace

double heading_of(const msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

HelmCoordinator::~HelmCoordinator() = default;

void HelmCoordinator::on_configure(runtime::Parameters& params) {
  if (!params.has("policy_file")) {
    params.fields().fail("component '" + name() +
                         "' needs parameter 'policy_file': a HELM policy written by "
                         "`icosa learn coordinate <experiment.yaml>` with save_policy set");
  }
  const auto file = params.require<std::string>("policy_file");
  const config::YamlField field = params.fields().child("policy_file");
  if (!std::filesystem::exists(file)) {
    field.fail("policy file '" + file +
               "' does not exist (write one with `icosa learn coordinate <experiment.yaml>` "
               "and save_policy set)");
  }
  policy_ = std::make_unique<coordination::HelmPolicy>(coordination::HelmPolicy::load(file));
  period_s_ = params.get_in_range("decision_period_s", 5.0, 1e-3, 1e6);
  tolerance_m_ = params.get_in_range("goal_tolerance_m", 1.0, 0.0, 1e6);
  listed_ids_ = params.get<std::vector<std::uint32_t>>("robot_ids", {});
  publish_goals_ = params.get<bool>("publish_goals", true);
  const auto heading_from = params.get<std::string>("heading_from", "motion");
  if (heading_from != "motion" && heading_from != "orientation") {
    params.fields().child("heading_from").fail("heading_from is motion or orientation");
  }
  heading_from_motion_ = heading_from == "motion";
  min_motion_m_ = params.get_in_range("min_motion_m", 0.5, 0.0, 1e6);
  tie_rng_.seed(static_cast<std::uint64_t>(params.get<std::int64_t>("seed", 1)));
  for (std::size_t i = 0; i < listed_ids_.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (listed_ids_[i] == listed_ids_[j]) {
        params.fields()
            .child("robot_ids")
            .fail("robot id " + std::to_string(listed_ids_[i]) + " listed twice");
      }
    }
  }
  assignments_out_ = create_publisher(runtime::topics::task_assignment);
  goals_out_ = create_publisher(runtime::topics::goal);
  create_subscription(runtime::topics::poi_set, [this](const msg::PoiSet& set) { on_pois(set); });
  create_subscription(runtime::topics::robot_state,
                      [this](const msg::RobotState& state) { on_state(state); });
}

void HelmCoordinator::on_pois(const msg::PoiSet& set) {
  pois_.clear();
  poi_ids_.clear();
  for (const msg::Poi& poi : set.pois()) {
    pois_.push_back(coordination::Poi{
        coordination::Vec2{poi.position_m().x(), poi.position_m().y()}, poi.value()});
    poi_ids_.push_back(static_cast<std::int32_t>(poi.poi_id()));
  }
  have_pois_ = true;
  // States that came first: decide now if they complete a round.
  if (!listed_ids_.empty() && due(next_decision_s_)) decide(next_decision_s_);
}

void HelmCoordinator::on_state(const msg::RobotState& state) {
  const double t = seconds_of(state.stamp());
  if (!listed_ids_.empty()) {
    bool listed = false;
    for (const auto id : listed_ids_) listed = listed || id == state.robot_id();
    if (!listed) return;
  }
  if (t + kTimeEpsilonS < next_decision_s_ - period_s_) {
    next_decision_s_ = 0.0;  // the world went back (a reset): start over
    newest_stamp_s_ = -1.0;
  }
  // Without a robot list, a state newer than the newest one held means the
  // newest round is complete: decide on it if it is at or after the decision time.
  if (listed_ids_.empty() && have_pois_ && t > newest_stamp_s_ + kTimeEpsilonS &&
      newest_stamp_s_ + kTimeEpsilonS >= next_decision_s_) {
    decide(next_decision_s_);
  }
  newest_stamp_s_ = std::max(newest_stamp_s_, t);
  Robot& robot = robots_[state.robot_id()];
  robot.yaw_rad = heading_of(state.body_pose().orientation());
  // The heading the policy sees is set at each decision (decide()).
  robot.pose = sim::rolling::RollingRobot{state.body_pose().position_m().x(),
                                          state.body_pose().position_m().y(), robot.yaw_rad};
  robot.stamp_s = t;
  if (!listed_ids_.empty() && have_pois_ && due(next_decision_s_)) decide(next_decision_s_);
}

bool HelmCoordinator::due(double time_s) const {
  for (const auto id : listed_ids_) {
    const auto found = robots_.find(id);
    if (found == robots_.end() || found->second.stamp_s + kTimeEpsilonS < time_s) return false;
  }
  return true;
}

void HelmCoordinator::decide(double time_s) {
  if (pois_.empty() || robots_.empty()) return;
  for (auto& [id, robot] : robots_) {
    // The direction the robot went since it was last min_motion_m away from here.
    const coordination::Vec2 at{robot.pose.x_m, robot.pose.y_m};
    if (!robot.at_last_decision) {
      robot.at_last_decision = at;
    } else if (coordination::distance(at, *robot.at_last_decision) >= min_motion_m_) {
      robot.motion_heading_rad =
          std::atan2(at.y - robot.at_last_decision->y, at.x - robot.at_last_decision->x);
      robot.at_last_decision = at;
    }
    robot.pose.heading_rad = heading_from_motion_ && robot.motion_heading_rad
                                 ? *robot.motion_heading_rad
                                 : robot.yaw_rad;
  }
  scratch_robots_.clear();
  for (const auto& [id, robot] : robots_) scratch_robots_.push_back(robot.pose);
  const msg::Time stamp = runtime::to_message_time(runtime::from_seconds(time_s));
  std::size_t agent = 0;
  for (const auto& [id, robot] : robots_) {
    const std::size_t task = policy_->choose_task(scratch_robots_, pois_, agent++, &tie_rng_);
    msg::TaskAssignment assignment;
    assignment.robot_id(id);
    assignment.stamp(stamp);
    assignment.poi_id(task < pois_.size() ? poi_ids_[task] : -1);
    assignments_out_.publish(assignment);
    if (task >= pois_.size() || !publish_goals_) continue;
    msg::Goal goal;
    goal.robot_id(id);
    goal.stamp(stamp);
    goal.target_m().x(pois_[task].position.x);
    goal.target_m().y(pois_[task].position.y);
    goal.target_m().z(0.0);
    goal.tolerance_m(tolerance_m_);
    goals_out_.publish(goal);
  }
  ++decisions_;
  // The next decision time after the newest state.
  double newest = time_s;
  for (const auto& [id, robot] : robots_) newest = std::max(newest, robot.stamp_s);
  while (next_decision_s_ <= newest + kTimeEpsilonS) next_decision_s_ += period_s_;
}

}  // namespace icosa::components
