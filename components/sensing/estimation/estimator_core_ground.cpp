// EstimatorCore's ground side: contacts and base face, odometry, beacon ranges, the estimate.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "components/sensing/estimation/estimator_core.hpp"
#include "components/sensing/estimation/rotation_math.hpp"

namespace icosa::components::sensing::estimation {
namespace {

constexpr double kVelocityTau_s = 0.1;  // the velocity's low-pass: odometry moves are mm steps
constexpr double kBeaconMemory_s = 1.0;
constexpr double kRangeGateSigmas = 4.0;
constexpr double kGroundBand_m = 0.02;  // without contacts: the end caps this near the lowest

}  // namespace

void EstimatorCore::update_contacts(double time_s, double dt) {
  // A degraded switch is left out; the healthy ones still say which end caps touch.
  EndCapFlags usable{};
  for (std::size_t n = 0; n < hull_->node_count() && n < kEndCaps; ++n)
    usable[n] = config_.use_contact_switches && health_.contact_usable(n);
  base_ = faces_.update(time_s, body_, pressed_, usable);
  if (config_.use_contact_switches) check_switches(dt);
}

void EstimatorCore::check_switches(double dt) {
  // On a face settled by gravity the pose says which end caps must touch: its three. One of
  // them released, among the lowest, while the other two press disagrees (not while leaning,
  // nor with fewer pressed: the robot may rest on an obstacle or another robot, tilted off the
  // face gravity names). A pressed end cap above the
  // base may touch an obstacle (a wall, a rock, a robot): it disagrees only in the top of the
  // robot, where nothing beside it reaches.
  if (base_.gravity_face < 0 || base_.gravity_face_s < config_.health.contact_settle_s) return;
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -lowest;
  for (const Eigen::Vector3d& lever : levers_) {
    lowest = std::min(lowest, lever.z());
    highest = std::max(highest, lever.z());
  }
  const double top = lowest + config_.health.contact_top_fraction * (highest - lowest);
  const auto& base = hull_->face_nodes(base_.gravity_face);
  const auto in_base = [&base](std::size_t n) {
    return std::count(base.begin(), base.end(), static_cast<int>(n)) > 0;
  };
  const auto base_pressed =
      std::count_if(base.begin(), base.end(), [this](int n) { return pressed_[n]; });
  for (std::size_t n = 0; n < hull_->node_count() && n < kEndCaps; ++n) {
    if (health_.health(n).contact == SensorCondition::dead) continue;
    const bool low = levers_[n].z() - lowest < config_.health.contact_height_m;
    SwitchEvidence evidence = SwitchEvidence::agrees;
    if (pressed_[n] && !low) {
      evidence = levers_[n].z() > top ? SwitchEvidence::disagrees : SwitchEvidence::aside;
    } else if (!pressed_[n] && low && in_base(n) && base_pressed == 2 && !base_.leaning) {
      evidence = SwitchEvidence::disagrees;
    }
    health_.observe_contact(n, evidence, base_.gravity_face, dt);
  }
}

double EstimatorCore::edge_length(int a, int b) const {
  // A cable's length from its transducer: l = rest length + tension / stiffness (taut).
  const auto it = muscle_between_.find(std::minmax(a, b));
  if (it == muscle_between_.end()) return 0.0;
  const Cable& cable = cables_[it->second];
  if (!cable.usable || cable.tension_n <= 0.0) return 0.0;
  return cable.rest_length_m + cable.tension_n / stiffness_n_m_[it->second];
}

void EstimatorCore::update_position(double dt) {
  // The end caps on the ground: the switches' (or the base face's), else the lowest.
  std::vector<bool> touching(hull_->node_count(), false);
  bool any = false;
  for (std::size_t n = 0; n < touching.size() && n < kEndCaps; ++n) {
    touching[n] = base_.node_in_contact[n];
    any = any || touching[n];
  }
  if (!any) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& lever : levers_) lowest = std::min(lowest, lever.z());
    for (std::size_t n = 0; n < touching.size(); ++n)
      touching[n] = levers_[n].z() - lowest < kGroundBand_m;
  }
  const Eigen::Vector3d move = odometry_.update(base_.face, touching, levers_);
  // The odometry's error grows with the distance rolled; a floor keeps the filter open.
  const double sigma = config_.odometry_noise_per_m * move.norm() + 1e-4 * std::sqrt(dt);
  position_->predict(move, sigma);
  if (dt > 0.0) velocity_ += (move / dt - velocity_) * std::min(1.0, dt / kVelocityTau_s);
}

void EstimatorCore::fuse_ranges(const Epoch& epoch) {
  const double tilt_sigma = std::sqrt(std::max(0.0, body_covariance_.trace() / 3.0));
  for (const auto& sample : epoch.ranges) {
    if (sample.end_cap >= hull_->node_count()) continue;
    const Eigen::Vector3d& lever = levers_[sample.end_cap];
    // The orientation's error moves the end cap by |lever| sigma.
    const double sigma = std::hypot(config_.noise.range_m, lever.norm() * tilt_sigma);
    for (const auto& range : sample.ranges) {
      if (range.beacon >= config_.beacons.size()) continue;
      beacon_heard_s_[range.beacon] = std::max(beacon_heard_s_[range.beacon], sample.time_s);
      position_->correct_range(lever, to_eigen(config_.beacons[range.beacon].position_m),
                               range.range_m, sigma, kRangeGateSigmas);
    }
  }
}

RobotEstimate EstimatorCore::estimate_at(double time_s) const {
  RobotEstimate out;
  out.time_s = time_s;
  for (std::size_t n = 0; n < hull_->node_count() && n < kEndCaps; ++n)
    out.health[n] = health_.health(n);
  if (!body_ready_) {
    // Nothing measured yet (the first samples are still on their way): the orientation is the
    // initial pose's if known, otherwise unknown, which its covariance says (pi^2 per axis).
    if (initial_.orientation_known) out.orientation = to_array(to_eigen(initial_.orientation));
    const double sigma = initial_.orientation_known ? 0.1 : std::numbers::pi;
    out.orientation_covariance = to_row_major(Eigen::Matrix3d::Identity() * sigma * sigma);
    out.position_m = {initial_.x_m, initial_.y_m, 0.0};
    return out;
  }
  // From the last epoch to time_s: turn on at the last rate, move at the last velocity.
  const double ahead = std::max(0.0, time_s - imu_time_s_);
  const Eigen::Quaterniond q = rotation_exp(body_rate_world_ * ahead) * body_;
  out.orientation = to_array(q);
  out.orientation_covariance = to_row_major(body_covariance_);
  out.position_m = to_vec3(position_->position() + velocity_ * std::max(0.0, time_s - time_s_));
  out.position_covariance = to_row_major(position_->covariance());
  out.velocity_m_s = to_vec3(velocity_);
  out.angular_velocity_rad_s = to_vec3(body_rate_world_);
  out.base_face = base_.face;
  out.base_face_source = base_.source;
  out.node_in_contact = base_.node_in_contact;
  out.leaning = base_.leaning;
  for (std::size_t b = 0; b < beacon_heard_s_.size(); ++b) {
    const bool heard = time_s - beacon_heard_s_[b] <= kBeaconMemory_s;
    out.beacons_heard += heard ? 1 : 0;
    if (!heard && b < 32) out.silent_beacons |= 1u << b;
  }
  return out;
}

}  // namespace icosa::components::sensing::estimation
