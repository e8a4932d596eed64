#include "components/sensing/estimation/rod_tracker.hpp"

#include <cmath>
#include <limits>

namespace icosa::components::sensing::estimation {
namespace {

const Eigen::Vector3d kUp(0.0, 0.0, 1.0);
// A rod without IMU readings coasts on its last rate with this error (rad/s).
constexpr double kCoastRateSigma = 0.2;

}  // namespace

void RodTracker::start(const std::vector<ImuInBody>& imus, const RodContext& context) {
  const Eigen::Vector3d up = mean_of(imus, &ImuInBody::force).mean;
  Eigen::Quaterniond q;
  if (context.use_magnetometers) {
    q = OrientationFilter::from_directions(up, kUp, mean_of(imus, &ImuInBody::field).mean,
                                           context.field_world);
  } else {
    // Gravity fixes the spin about the rod's axis once the axis is known from the body.
    const Eigen::Quaterniond body = context.body_guess.value_or(Eigen::Quaterniond::Identity());
    q = OrientationFilter::from_directions(layout_.direction, body * layout_.direction, up, kUp);
  }
  filter_.emplace(q, 0.1);
}

void RodTracker::update(double time_s, const std::vector<ImuInBody>& imus,
                        const RodContext& context) {
  if (imus.empty()) {
    if (filter_) filter_->propagate(rate_, time_s - time_s_, kCoastRateSigma);
    time_s_ = time_s;
    ++coasting_;
    return;
  }
  const double dt = filter_ ? time_s - time_s_ : 0.0;
  if (!filter_) start(imus, context);
  const VectorMean rate = mean_of(imus, &ImuInBody::rate);
  const NoiseAssumptions& noise = *context.noise;
  const double rate_var = noise.gyro_rad_s * noise.gyro_rad_s + rate.spread_sq / 3.0;
  // The mean of the rates at both ends of the step (the trapezoid: second order, and a step
  // over a dropped epoch turns as far as the rates between say).
  if (dt > 0.0 && coasting_ == 0) angular_acceleration_ = (rate.mean - rate_) / dt;
  const Eigen::Vector3d step_rate =
      coasting_ == 0 ? Eigen::Vector3d(0.5 * (rate_ + rate.mean)) : rate.mean;
  rate_ = rate.mean;
  filter_->propagate(step_rate, dt, std::sqrt(rate_var / rate.count));
  time_s_ = time_s;
  coasting_ = 0;
  correct(imus, context);
}

void RodTracker::correct(const std::vector<ImuInBody>& imus, const RodContext& context) {
  const NoiseAssumptions& noise = *context.noise;
  const double inf = std::numeric_limits<double>::infinity();
  // Each end's specific force carries its turn about the rod's centre, a x s + w x (w x s)
  // (several m/s^2 while flopping): taken out, both ends measure the centre's, and one end
  // alone (the other dropped or dead) does too.
  std::vector<ImuInBody> centred = imus;
  for (ImuInBody& imu : centred) {
    const double side = static_cast<int>(imu.end_cap) == layout_.node_b ? 1.0 : -1.0;
    const Eigen::Vector3d station = side * half_length_m_ * layout_.direction;
    imu.force -= angular_acceleration_.cross(station) + rate_.cross(rate_.cross(station));
  }
  const VectorMean force = mean_of(centred, &ImuInBody::force);
  const double g = context.gravity_m_s2, magnitude = force.mean.norm(), n = force.count;
  if (magnitude > 1e-3) {
    // The mean of the two ends is the rod centre's specific force: gravity plus the robot's
    // acceleration and the centre's turn about the robot's (|w|^2 r): both tilt the
    // direction, so both inflate its sigma (rad).
    // The centre's own acceleration is unknown: |f| - g shows part of it; the rod's rate and
    // angular acceleration times its centre's distance from the robot's bound the rest (the rod
    // turning about the robot's centre), so both inflate the sigma.
    const double turning =
        (rate_.squaredNorm() + angular_acceleration_.norm()) * layout_.centre.norm() / g;
    const double dynamic = std::abs(magnitude - g) / g + turning;
    const double per_axis =
        noise.accelerometer_m_s2 * noise.accelerometer_m_s2 + force.spread_sq / 3.0;
    const double sigma = std::sqrt(per_axis / n / (magnitude * magnitude) + dynamic * dynamic);
    filter_->correct(force.mean, kUp, sigma, inf);
  }
  if (!context.use_magnetometers) return;
  const VectorMean field = mean_of(imus, &ImuInBody::field);
  const double reference = context.field_world.norm(), measured = field.mean.norm();
  if (measured < 1e-6 || reference < 1e-6) return;
  // A field of another strength than the world's is disturbed (iron nearby): trust it less.
  const double disturbed = std::abs(measured - reference) / reference;
  const double per_axis = noise.magnetometer_ut * noise.magnetometer_ut + field.spread_sq / 3.0;
  const double sigma = std::sqrt(per_axis / n / (measured * measured) + disturbed * disturbed);
  filter_->correct(field.mean, context.field_world, sigma, inf);
}

double RodTracker::direction_sigma() const {
  const Eigen::Matrix3d p = filter_->world_covariance();
  const Eigen::Vector3d d = world_direction();
  return std::sqrt(std::max(0.0, 0.5 * (p.trace() - d.dot(p * d))));
}

}  // namespace icosa::components::sensing::estimation
