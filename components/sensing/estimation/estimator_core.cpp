#include "components/sensing/estimation/estimator_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "components/sensing/estimation/rotation_math.hpp"

namespace icosa::components::sensing::estimation {
namespace {

// A robot counts as quiet (its IMUs' gravity and field comparable) below this rate, and
// while both accelerometers of a rod read gravity within this share: an impact (a landing,
// a bump into a rock or another robot) jerks one end before the rate shows it.
constexpr double kQuietRate_rad_s = 0.3;
constexpr double kQuietForceShare = 0.2;
// The rods vibrate (the world's cables are stiff springs): at 0.02 rad/s the two ends' specific
// forces were 10 degrees apart, and good IMUs were flagged inconsistent in the POI field. The
// ends are compared on their forces averaged over this time constant while quiet (restarted
// by any motion, compared once one constant old), which a knocked IMU's offset survives and
// the vibration does not.
constexpr double kForceAverageTau_s = 0.5;
// A rod without IMUs for this many epochs takes its direction from the body again.
constexpr int kCoastLimit = 50;

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

EstimatorCore::EstimatorCore(const sim::model::TensegrityModel& model,
                             std::shared_ptr<const HullGeometry> hull,
                             std::vector<Eigen::Quaterniond> mountings,
                             const EstimatorConfig& config, const InitialPose& initial)
    : hull_(std::move(hull)),
      mountings_(std::move(mountings)),
      config_(config),
      initial_(initial),
      cables_(model.muscles.size()),
      health_(model.nodes.size(), config.health, config.rate_hz),
      faces_(*hull_, config.face_tolerance_rad, config.settle_s, config.lean_after_s),
      odometry_(*hull_,
                config.ground_height_m + (model.rods.empty() ? 0.0 : model.rods.front().radius_m)),
      shape_(model, *hull_, config.shape_prior_m),
      beacon_heard_s_(config.beacons.size(), -std::numeric_limits<double>::infinity()) {
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    const auto& muscle = model.muscles[m];
    muscle_between_[std::minmax(muscle.node_a, muscle.node_b)] = static_cast<int>(m);
    cable_nodes_.emplace_back(muscle.node_a, muscle.node_b);
    stiffness_n_m_.push_back(muscle.stiffness_n_m);
  }
  for (std::size_t r = 0; r < hull_->rod_count(); ++r) {
    const RodLayout& rod = hull_->rod(r);
    const Eigen::Vector3d span =
        hull_->node_from_centre(rod.node_b) - hull_->node_from_centre(rod.node_a);
    rods_.emplace_back(rod, 0.5 * span.norm());
  }
}

void EstimatorCore::record(const sim::sensors::EndCapSample& sample) {
  health_.observe(sample);
  if (sample.end_cap < kEndCaps && sample.contact_ok) pressed_[sample.end_cap] = sample.contact;
  for (std::size_t c = 0; c < sample.cables.size(); ++c) {
    const auto& cable = sample.cables[c];
    if (cable.muscle < 0 || static_cast<std::size_t>(cable.muscle) >= cables_.size()) continue;
    cables_[cable.muscle] =
        Cable{cable.rest_length_m, cable.tension_n,
              cable.tension_ok && cable.motor_ok && health_.tension_usable(sample.end_cap, c)};
  }
}

void EstimatorCore::process(const Epoch& epoch) {
  const double dt = started_ ? epoch.time_s - time_s_ : 0.0;
  if (!epoch.end_caps.empty()) {
    health_.expect_epoch(epoch.time_s);
    for (const auto& sample : epoch.end_caps) record(sample);
    fuse_imus(epoch);
  }
  if (!body_ready_) return;  // nothing to anchor a position to before the first fit
  if (!epoch.end_caps.empty()) {
    update_contacts(epoch.time_s, dt);
    update_position(dt);
  }
  fuse_ranges(epoch);
  time_s_ = epoch.time_s;
  started_ = true;
}

RodContext EstimatorCore::rod_context() const {
  RodContext context;
  context.noise = &config_.noise;
  context.gravity_m_s2 = config_.gravity_m_s2;
  context.field_world = to_eigen(config_.magnetic_field_ut);
  context.use_magnetometers = config_.use_magnetometers;
  if (body_ready_)
    context.body_guess = body_;
  else if (initial_.orientation_known)
    context.body_guess = to_eigen(initial_.orientation);
  return context;
}

void EstimatorCore::fuse_imus(const Epoch& epoch) {
  RodImus candidates(rods_.size());
  for (const auto& sample : epoch.end_caps) {
    if (sample.end_cap >= mountings_.size() || hull_->rod_of_node(sample.end_cap) < 0) continue;
    const SensorCondition condition = health_.health(sample.end_cap).imu;
    if (condition != SensorCondition::ok && condition != SensorCondition::inconsistent) continue;
    candidates[hull_->rod_of_node(sample.end_cap)].push_back(imu_in_body(sample, mountings_));
  }
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    if (candidates[r].size() == 2) check_pair(candidates[r], r, epoch.time_s - imu_time_s_);
  }
  const RodContext context = rod_context();
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    std::vector<ImuInBody> usable;
    for (const ImuInBody& imu : candidates[r]) {
      if (health_.imu_usable(imu.end_cap)) usable.push_back(imu);
    }
    rods_[r].update(epoch.time_s, usable, context);
  }
  imu_time_s_ = epoch.time_s;
  fit_body_to_rods();
}

void EstimatorCore::average_force(const ImuInBody& imu, double dt, bool quiet, double allowance) {
  QuietForce& average = quiet_force_.at(imu.end_cap);
  if (!quiet || average.age_s < 0.0) {
    average = quiet ? QuietForce{imu.force, allowance, 0.0} : QuietForce{};
    return;
  }
  const double share = std::min(1.0, dt / kForceAverageTau_s);
  average.mean += share * (imu.force - average.mean);
  average.allowance += share * (allowance - average.allowance);
  average.age_s += dt;
}

// The two IMUs of one rod measure the same rigid body: beyond k sigma apart, the one farther
// from what the body predicts is inconsistent.
void EstimatorCore::check_pair(const std::vector<ImuInBody>& pair, std::size_t rod, double dt) {
  const NoiseAssumptions& noise = config_.noise;
  const double k = config_.health.inconsistent_sigmas, g = config_.gravity_m_s2;
  const double rate_sigma = std::sqrt(6.0) * noise.gyro_rad_s;
  bool disagree = (pair[0].rate - pair[1].rate).norm() > k * rate_sigma;
  const double rate = 0.5 * (pair[0].rate + pair[1].rate).norm();
  const auto reads_gravity = [g](const ImuInBody& imu) {
    return std::abs(imu.force.norm() - g) < kQuietForceShare * g;
  };
  const bool quiet = rate < kQuietRate_rad_s && reads_gravity(pair[0]) && reads_gravity(pair[1]);
  // The ends' accelerations differ by (|w|^2 + |a|) times the rod's length.
  const RodLayout& layout = hull_->rod(rod);
  const double length =
      (hull_->node_from_centre(layout.node_b) - hull_->node_from_centre(layout.node_a)).norm();
  const double turning =
      rate * rate + (rods_[rod].ready() ? rods_[rod].angular_acceleration().norm() : 0.0);
  for (const ImuInBody& imu : pair) average_force(imu, dt, quiet, turning * length / g);
  if (quiet) {
    const double force_sigma = std::sqrt(2.0) * noise.accelerometer_m_s2 / g;
    const double field_sigma = std::sqrt(2.0) * noise.magnetometer_ut /
                               std::max(1.0, to_eigen(config_.magnetic_field_ut).norm());
    const QuietForce& force_0 = quiet_force_.at(pair[0].end_cap);
    const QuietForce& force_1 = quiet_force_.at(pair[1].end_cap);
    const bool averaged = std::min(force_0.age_s, force_1.age_s) >= kForceAverageTau_s;
    disagree = disagree || (averaged && angle(force_0.mean, force_1.mean) >
                                            k * force_sigma + force_0.allowance);
    if (config_.use_magnetometers)
      disagree = disagree || angle(pair[0].field, pair[1].field) > k * field_sigma;
  }
  if (!disagree || !body_ready_) {
    for (const ImuInBody& imu : pair) health_.observe_imu_agreement(imu.end_cap, false);
    return;
  }
  const bool first_worse = body_residual(pair[0], rod) > body_residual(pair[1], rod);
  health_.observe_imu_agreement(pair[0].end_cap, first_worse);
  health_.observe_imu_agreement(pair[1].end_cap, !first_worse);
}

// How far one IMU is from the body's prediction, in what the rod's free spin leaves alone:
// the cosines of its rod's axis with gravity and the field, and its rate.
double EstimatorCore::body_residual(const ImuInBody& imu, std::size_t rod) const {
  const Eigen::Vector3d axis = hull_->rod(rod).direction;
  const Eigen::Vector3d up = body_.conjugate() * Eigen::Vector3d::UnitZ();
  double residual = std::abs(imu.force.normalized().dot(axis) - up.dot(axis));
  if (config_.use_magnetometers) {
    const Eigen::Vector3d field =
        body_.conjugate() * to_eigen(config_.magnetic_field_ut).normalized();
    residual += std::abs(imu.field.normalized().dot(axis) - field.dot(axis));
  }
  const Eigen::Vector3d rate_in_rod = rods_[rod].orientation().conjugate() * body_rate_world_;
  return residual + (imu.rate - rate_in_rod).norm();
}

void EstimatorCore::fit_body_to_rods() {
  std::vector<RodDirection> directions;
  std::vector<RodRate> rates;
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    if (!rods_[r].ready()) continue;
    // Deformation turns a rod's direction from the rest shape's: mounting_rad of noise.
    const double sigma = std::hypot(rods_[r].direction_sigma(), config_.noise.mounting_rad);
    directions.push_back({hull_->rod(r).direction, rods_[r].world_direction(), sigma});
    rates.push_back(
        {rods_[r].world_direction(), rods_[r].world_rate(), rods_[r].coasting() ? 0.01 : 1.0});
  }
  const BodyFit fit = fit_body(directions);
  if (!fit.ok) return;
  body_ = fit.orientation;
  body_covariance_ = fit.covariance;
  body_rate_world_ = body_rate(rates);
  reconstruct_shape();
  if (body_ready_) return;
  body_ready_ = true;
  odometry_.start(initial_.x_m, initial_.y_m, levers_);
  position_.emplace(odometry_.centre(), 0.02);
}

// The body as best_fit_orientation sees it: the rigid fit of the model's nodes onto the
// current shape's (both about their centroids).
void EstimatorCore::reconstruct_shape() {
  std::vector<Eigen::Vector3d> directions;
  for (std::size_t r = 0; r < rods_.size(); ++r) {
    const bool tracked = rods_[r].ready() && rods_[r].coasting() < kCoastLimit;
    directions.push_back(tracked ? rods_[r].world_direction() : body_ * hull_->rod(r).direction);
  }
  std::vector<double> lengths;
  for (std::size_t m = 0; m < cables_.size(); ++m) {
    lengths.push_back(edge_length(cable_nodes_[m].first, cable_nodes_[m].second));
  }
  if (!config_.reconstruct_shape) {
    levers_.clear();
    for (std::size_t n = 0; n < hull_->node_count(); ++n)
      levers_.push_back(body_ * hull_->node_from_centre(n));
    return;
  }
  levers_ = shape_.solve(directions, lengths, body_);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(), model_centroid = Eigen::Vector3d::Zero();
  for (std::size_t n = 0; n < levers_.size(); ++n) {
    centroid += levers_[n] / levers_.size();
    model_centroid += hull_->node_from_centre(n) / levers_.size();
  }
  std::vector<Eigen::Vector3d> model, world;
  for (std::size_t n = 0; n < levers_.size(); ++n) {
    model.push_back(hull_->node_from_centre(n) - model_centroid);
    world.push_back(levers_[n] - centroid);
  }
  body_ = fit_rotation(model, world, std::vector<double>(levers_.size(), 1.0));
}

}  // namespace icosa::components::sensing::estimation
