#pragma once

#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "components/sensing/estimation/body_frame_imu.hpp"
#include "components/sensing/estimation/estimator_config.hpp"
#include "components/sensing/estimation/hull_geometry.hpp"
#include "components/sensing/estimation/orientation_filter.hpp"

// One rod's orientation from the IMUs of its two end caps: the multiplicative EKF of
// orientation_filter.hpp, propagated by the rod's gyros and corrected by its accelerometers'
// gravity and its magnetometers' field. Both IMUs sit on the same rigid body, so in the model
// frame (through their mountings) they measure the same rate, field and, at the rod's
// centre, specific force; the filter's orientation is the model frame as this rod sees it,
// which includes the rod's free spin about its own axis.
namespace icosa::components::sensing::estimation {

struct RodContext {
  const NoiseAssumptions* noise = nullptr;
  double gravity_m_s2 = 9.81;
  Eigen::Vector3d field_world = Eigen::Vector3d::Zero();
  bool use_magnetometers = true;
  // The body orientation to start from when the magnetometers cannot fix the heading.
  std::optional<Eigen::Quaterniond> body_guess;
};

class RodTracker {
 public:
  RodTracker(const RodLayout& layout, double half_length_m)
      : layout_(layout), half_length_m_(half_length_m) {}

  // One epoch with this rod's usable IMUs (readings turned through their mountings).
  void update(double time_s, const std::vector<ImuInBody>& imus, const RodContext& context);

  bool ready() const { return filter_.has_value(); }
  const Eigen::Quaterniond& orientation() const { return filter_->orientation(); }
  Eigen::Vector3d world_direction() const { return orientation() * layout_.direction; }
  Eigen::Vector3d world_rate() const { return orientation() * rate_; }
  // The rod's angular acceleration at the last epoch (model frame as the rod sees it).
  const Eigen::Vector3d& angular_acceleration() const { return angular_acceleration_; }
  // The standard deviation of the rod's direction across itself (rad, per axis).
  double direction_sigma() const;
  // Epochs since the rod last had a usable IMU.
  int coasting() const { return coasting_; }

 private:
  void start(const std::vector<ImuInBody>& imus, const RodContext& context);
  void correct(const std::vector<ImuInBody>& imus, const RodContext& context);

  RodLayout layout_;
  double half_length_m_;
  std::optional<OrientationFilter> filter_;
  Eigen::Vector3d rate_ = Eigen::Vector3d::Zero();  // model frame as the rod sees it
  Eigen::Vector3d angular_acceleration_ = Eigen::Vector3d::Zero();
  double time_s_ = 0.0;
  int coasting_ = 0;
};

}  // namespace icosa::components::sensing::estimation
