#pragma once

#include <Eigen/Dense>

// The centre's position as an EKF over p (3D): the odometry's moves are the process, with
// noise growing with the distance moved; each beacon range is one update with
// h = |p + lever - beacon|, lever the ranging end cap's offset from the centre (world frame).
// A 3D state rather than 2D plus a height from geometry: the ranges and the odometry both
// observe the height, and the filter stays one linear-algebra path for any terrain.
namespace icosa::components::sensing::estimation {

class PositionFilter {
 public:
  PositionFilter(const Eigen::Vector3d& initial, double sigma_m);

  // Moves by `move` with an error of sigma_m per axis.
  void predict(const Eigen::Vector3d& move, double sigma_m);
  // One range; false (rejected) when its innovation exceeds gate_sigmas.
  bool correct_range(const Eigen::Vector3d& lever, const Eigen::Vector3d& beacon, double range_m,
                     double sigma_m, double gate_sigmas);

  const Eigen::Vector3d& position() const { return p_; }
  const Eigen::Matrix3d& covariance() const { return cov_; }

 private:
  Eigen::Vector3d p_;
  Eigen::Matrix3d cov_;
};

}  // namespace icosa::components::sensing::estimation
