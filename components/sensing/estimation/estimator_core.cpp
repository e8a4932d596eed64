#include "components/sensing/estimation/estimator_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "components/sensing/estimation/rotation_math.hpp"

namespace icosa::components::sensing::estimation {
namespace {

const Eigen::Vector3d kUp(0.0, 0.0, 1.0);
// A robot counts as quiet (its IMUs comparable with each other) below these.
constexpr double kQuietRate_rad_s = 0.3;
constexpr double kQuietForce_m_s2 = 1.0;
// How much a departure of |specific force| from g inflates the gravity direction's sigma
// (rad per unit of relative departure): an acceleration of 0.1 g may tilt it by ~6 degrees.
constexpr double kDynamicInflation = 1.0;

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
      faces_(*hull_, config.face_tolerance_rad, config.settle_s),
      odometry_(*hull_,
                config.ground_height_m + (model.rods.empty() ? 0.0 : model.rods.front().radius_m)),
      beacon_heard_s_(config.beacons.size(), -std::numeric_limits<double>::infinity()) {
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    const auto& muscle = model.muscles[m];
    muscle_between_[std::minmax(muscle.node_a, muscle.node_b)] = static_cast<int>(m);
    stiffness_n_m_.push_back(muscle.stiffness_n_m);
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
  if (!orientation_) return;  // nothing to anchor a position to before the first IMU reading
  if (!epoch.end_caps.empty()) {
    update_contacts(epoch.time_s, dt);
    update_position(dt);
  }
  fuse_ranges(epoch);
  time_s_ = epoch.time_s;
  started_ = true;
}

void EstimatorCore::fuse_imus(const Epoch& epoch) {
  std::vector<ImuInBody> candidates, usable;
  for (const auto& sample : epoch.end_caps) {
    if (sample.end_cap >= mountings_.size()) continue;
    const SensorCondition condition = health_.health(sample.end_cap).imu;
    if (condition != SensorCondition::ok && condition != SensorCondition::inconsistent) continue;
    candidates.push_back(imu_in_body(sample, mountings_));
    if (condition == SensorCondition::ok) usable.push_back(candidates.back());
  }
  const double dt = orientation_ ? epoch.time_s - imu_time_s_ : 0.0;
  if (usable.empty()) {
    // No IMU this epoch: coast on the last rate, its error growing.
    if (orientation_) orientation_->propagate(body_rate_, dt, 0.2);
    if (orientation_) imu_time_s_ = epoch.time_s;
    return;
  }
  if (!orientation_) initialise(usable);
  // The rods' rates differ from the body's as the robot deforms: their mean is the body's,
  // their spread part of its error.
  const VectorMean rate = mean_of(usable, &ImuInBody::rate);
  const double rate_var =
      config_.noise.gyro_rad_s * config_.noise.gyro_rad_s + rate.spread_sq / 3.0;
  body_rate_ = rate.mean;
  orientation_->propagate(body_rate_, dt, std::sqrt(rate_var / rate.count));
  imu_time_s_ = epoch.time_s;
  check_consistency(candidates, usable);
  correct_gravity(usable);
  if (config_.use_magnetometers) correct_field(usable);
}

void EstimatorCore::initialise(const std::vector<ImuInBody>& usable) {
  Eigen::Quaterniond q = to_eigen(initial_.orientation);
  double sigma = 0.02;
  if (!initial_.orientation_known) {
    // Gravity fixes the tilt; the field (or, without magnetometers, the model's x axis
    // taken as the world's) the heading.
    const Eigen::Vector3d up_body = mean_of(usable, &ImuInBody::force).mean;
    const Eigen::Vector3d field_body = config_.use_magnetometers
                                           ? mean_of(usable, &ImuInBody::field).mean
                                           : Eigen::Vector3d::UnitX().eval();
    const Eigen::Vector3d field_world = config_.use_magnetometers
                                            ? to_eigen(config_.magnetic_field_ut)
                                            : Eigen::Vector3d::UnitX().eval();
    q = OrientationFilter::from_directions(up_body, kUp, field_body, field_world);
    sigma = 0.1;
  }
  orientation_.emplace(q, sigma);
  odometry_.start(initial_.x_m, initial_.y_m, q);
  position_.emplace(odometry_.centre(), 0.02);
}

void EstimatorCore::check_consistency(const std::vector<ImuInBody>& candidates,
                                      const std::vector<ImuInBody>& usable) {
  const VectorMean force = mean_of(usable, &ImuInBody::force);
  const double g = config_.gravity_m_s2;
  const bool quiet =
      body_rate_.norm() < kQuietRate_rad_s && std::abs(force.mean.norm() - g) < kQuietForce_m_s2;
  if (!quiet || usable.size() < 4) return;
  const NoiseAssumptions& noise = config_.noise;
  const double k = config_.health.inconsistent_sigmas;
  const double mount_sq = 2.0 * noise.mounting_rad * noise.mounting_rad;
  const double field_ut = std::max(1.0, to_eigen(config_.magnetic_field_ut).norm());
  const double force_sigma = std::sqrt(std::pow(noise.accelerometer_m_s2 / g, 2) + mount_sq);
  const double field_sigma = std::sqrt(std::pow(noise.magnetometer_ut / field_ut, 2) + mount_sq);
  const double rate_sigma =
      std::sqrt(3.0) * noise.gyro_rad_s + noise.mounting_rad * body_rate_.norm();
  for (const ImuInBody& imu : candidates) {
    std::vector<ImuInBody> others;
    for (const ImuInBody& other : usable) {
      if (other.end_cap != imu.end_cap) others.push_back(other);
    }
    const auto angle = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return std::atan2(a.cross(b).norm(), a.dot(b));
    };
    bool disagrees = angle(imu.force, mean_of(others, &ImuInBody::force).mean) > k * force_sigma ||
                     (imu.rate - mean_of(others, &ImuInBody::rate).mean).norm() > k * rate_sigma;
    if (config_.use_magnetometers) {
      disagrees =
          disagrees || angle(imu.field, mean_of(others, &ImuInBody::field).mean) > k * field_sigma;
    }
    health_.observe_imu_agreement(imu.end_cap, disagrees);
  }
}

void EstimatorCore::correct_gravity(const std::vector<ImuInBody>& usable) {
  const VectorMean force = mean_of(usable, &ImuInBody::force);
  const double magnitude = force.mean.norm();
  if (magnitude < 1e-3) return;  // free fall: no direction
  const NoiseAssumptions& noise = config_.noise;
  const double g = config_.gravity_m_s2;
  const double n = force.count;
  // Sensor noise and the IMUs' spread (rotation about the centre, deformation) average over
  // the IMUs; an acceleration of the whole robot does not, so |f| - g inflates the sigma.
  const double per_axis =
      noise.accelerometer_m_s2 * noise.accelerometer_m_s2 + force.spread_sq / 3.0;
  const double dynamic = kDynamicInflation * std::abs(magnitude - g) / g;
  const double sigma = std::sqrt(per_axis / n / (magnitude * magnitude) +
                                 noise.mounting_rad * noise.mounting_rad / n + dynamic * dynamic);
  orientation_->correct(force.mean, kUp, sigma, std::numeric_limits<double>::infinity());
}

void EstimatorCore::correct_field(const std::vector<ImuInBody>& usable) {
  const VectorMean field = mean_of(usable, &ImuInBody::field);
  const double magnitude = field.mean.norm();
  const Eigen::Vector3d reference = to_eigen(config_.magnetic_field_ut);
  if (magnitude < 1e-6 || reference.norm() < 1e-6) return;
  const NoiseAssumptions& noise = config_.noise;
  const double n = field.count;
  // A field of another strength than the world's is disturbed (iron nearby): trust it less.
  const double disturbed = std::abs(magnitude - reference.norm()) / reference.norm();
  const double per_axis = noise.magnetometer_ut * noise.magnetometer_ut + field.spread_sq / 3.0;
  const double sigma =
      std::sqrt(per_axis / n / (magnitude * magnitude) +
                noise.mounting_rad * noise.mounting_rad / n + disturbed * disturbed);
  orientation_->correct(field.mean, reference, sigma, std::numeric_limits<double>::infinity());
}

}  // namespace icosa::components::sensing::estimation
