#include "components/coordinator/helm_coordinator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "components/runtime/message_time.hpp"
#include "components/runtime/robot_ids_parameter.hpp"
#include "coordination/helm/helm_policy.hpp"

namespace icosa::components::coordinator {
namespace {

using runtime::seconds_of;

constexpr double kTimeEpsilonS = 1e-9;
// A state more than this many decision periods (and at least kMinJumpS) away from the newest
// accepted one is off the timeline: states come many times per decision period, so even a
// lost stretch of them is far shorter.
constexpr double kJumpPeriods = 10.0;
constexpr double kMinJumpS = 60.0;

}  // namespace

double heading_of(const msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

HelmCoordinator::~HelmCoordinator() = default;

void HelmCoordinator::on_configure(runtime::Parameters& params) {
  period_s_ = params.get_in_range("decision_period_s", 5.0, 1e-3, 1e6);
  tolerance_m_ = params.get_in_range("goal_tolerance_m", 1.0, 0.0, 1e6);
  listed_ids_ = runtime::read_robot_ids(params);
  publish_goals_ = params.get<bool>("publish_goals", true);
  const auto heading_from = params.get<std::string>("heading_from", "motion");
  if (heading_from != "motion" && heading_from != "orientation") {
    params.fields().child("heading_from").fail("heading_from is motion or orientation");
  }
  heading_from_motion_ = heading_from == "motion";
  min_motion_m_ = params.get_in_range("min_motion_m", 0.5, 0.0, 1e6);
  tie_rng_.seed(static_cast<std::uint64_t>(params.get<std::int64_t>("seed", 1)));
  // Last of the parameters: `icosa components --params` lists those before it.
  const auto file = params.require_input_file(
      "policy_file",
      "a HELM policy is written by `icosa learn coordinate <experiment.yaml>` with save_policy "
      "set");
  policy_ =
      std::make_unique<coordination::helm::HelmPolicy>(coordination::helm::HelmPolicy::load(file));
  assignments_out_ = create_publisher(runtime::topics::task_assignment);
  goals_out_ = create_publisher(runtime::topics::goal);
  create_subscription(runtime::topics::poi_set, [this](const msg::PoiSet& set) { on_pois(set); });
  create_subscription(runtime::topics::robot_state,
                      [this](const msg::RobotState& state) { on_state(state); });
}

void HelmCoordinator::on_pois(const msg::PoiSet& set) {
  pois_.clear();
  poi_ids_.clear();
  std::size_t skipped = 0;
  for (const msg::Poi& poi : set.pois()) {
    if (!all_finite(poi)) {  // untrusted input: a NaN position would reach the policy
      ++skipped;
      continue;
    }
    pois_.push_back(coordination::domains::Poi{
        coordination::domains::Vec2{poi.position_m().x(), poi.position_m().y()}, poi.value()});
    poi_ids_.push_back(static_cast<std::int32_t>(poi.poi_id()));
  }
  if (skipped > 0) {
    report(runtime::StatusLevel::warning,
           "left " + std::to_string(skipped) + " of the poi_set's " +
               std::to_string(set.pois().size()) +
               " POIs out: their position or value is not a finite number");
  }
  have_pois_ = true;
  // States that came first: decide now if they complete a round.
  if (!listed_ids_.empty() && due(next_decision_s())) decide(next_decision_s());
}

std::string HelmCoordinator::off_timeline(double t) const {
  if (newest_stamp_s_ < 0.0) return "";  // the first state: nothing to compare it with
  const double jump_s = std::max(kJumpPeriods * period_s_, kMinJumpS);
  if (t > newest_stamp_s_ + jump_s || t + jump_s < newest_stamp_s_) {
    return "stamped " + std::to_string(t) + " s, more than " + std::to_string(jump_s) +
           " s from the newest state (" + std::to_string(newest_stamp_s_) + " s)";
  }
  if (t + kTimeEpsilonS < next_decision_s() - period_s_) {
    return "stamped " + std::to_string(t) + " s, before the round decided last (" +
           std::to_string(next_decision_s() - period_s_) + " s)";
  }
  return "";
}

void HelmCoordinator::drop_state(std::uint32_t robot_id, const std::string& why) {
  if (!dropped_states_.count(robot_id)) return;
  report(runtime::StatusLevel::warning, "dropped a robot_state of robot " +
                                            std::to_string(robot_id) + ": " + why +
                                            " (later ones are dropped and counted silently)");
}

void HelmCoordinator::on_state(const msg::RobotState& state) {
  const double t = seconds_of(state.stamp());
  if (!listed_ids_.empty()) {
    bool listed = false;
    for (const auto id : listed_ids_) listed = listed || id == state.robot_id();
    if (!listed) return;
  }
  // Untrusted input: numbers the policy cannot use, and stamps off the timeline.
  if (!all_finite(state) || !std::isfinite(t) || t < 0.0) {
    drop_state(state.robot_id(), std::isfinite(t) && t < 0.0
                                     ? "stamped before sim time 0"
                                     : "a pose or velocity that is not a finite number");
    return;
  }
  if (const std::string why = off_timeline(t); !why.empty()) {
    if (++outliers_in_a_row_ < kOutlierRun) {
      drop_state(state.robot_id(), why);
      return;
    }
    // States keep coming off the timeline: the world went back (a reset) or the stamps moved
    // on for good (a bag that loops or skips). Start over from this one.
    log("robot_state stamps moved to " + std::to_string(t) + " s (" + std::to_string(kOutlierRun) +
        " in a row off the timeline): starting over");
    robots_.clear();
    next_round_ = 0;
    newest_stamp_s_ = -1.0;
  }
  outliers_in_a_row_ = 0;
  // Without a robot list, a state newer than the newest one held means the
  // newest round is complete: decide on it if it is at or after the decision time.
  if (listed_ids_.empty() && have_pois_ && t > newest_stamp_s_ + kTimeEpsilonS &&
      newest_stamp_s_ + kTimeEpsilonS >= next_decision_s()) {
    decide(next_decision_s());
  }
  newest_stamp_s_ = std::max(newest_stamp_s_, t);
  Robot& robot = robots_[state.robot_id()];
  robot.yaw_rad = heading_of(state.body_pose().orientation());
  // The heading the policy sees is set at each decision (decide()).
  robot.pose = sim::abstract::AbstractRobot{state.body_pose().position_m().x(),
                                            state.body_pose().position_m().y(), robot.yaw_rad};
  robot.stamp_s = t;
  if (!listed_ids_.empty() && have_pois_ && due(next_decision_s())) decide(next_decision_s());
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
    const coordination::domains::Vec2 at{robot.pose.x_m, robot.pose.y_m};
    if (!robot.at_last_decision) {
      robot.at_last_decision = at;
    } else if (coordination::domains::distance(at, *robot.at_last_decision) >= min_motion_m_) {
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
  // The next decision time after the newest state: the first whole period past it, found by
  // arithmetic (stamps are accepted only near the timeline, but a loop of one period at a
  // time would still be as long as the stamp is far from 0).
  double newest = time_s;
  for (const auto& [id, robot] : robots_) newest = std::max(newest, robot.stamp_s);
  const auto past_newest =
      static_cast<std::int64_t>(std::floor((newest + kTimeEpsilonS) / period_s_)) + 1;
  next_round_ = std::max(next_round_ + 1, past_newest);
}

}  // namespace icosa::components::coordinator
