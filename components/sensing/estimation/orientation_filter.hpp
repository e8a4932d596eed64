#pragma once

#include <Eigen/Dense>

// An orientation as a multiplicative (error-state) extended Kalman filter: the nominal
// orientation is a unit quaternion, the state is the small rotation error in the body frame
// (q_true = q * exp(delta)), 3 x 3 covariance. The estimator runs one per rod
// (rod_tracker.hpp). Why an EKF and not a UKF: the error stays
// within a few degrees (gravity and field corrections at 100 Hz), where the linearisation's
// error is second order in it, far below the sensors' noise; a UKF would cost seven sigma
// points of the same propagation for the same answer (docs/estimation.md).
namespace icosa::components::sensing::estimation {

class OrientationFilter {
 public:
  OrientationFilter(const Eigen::Quaterniond& initial, double sigma_rad);

  // Turns by the body-frame rate over dt; rate_sigma (rad/s per axis) is the rate's error.
  void propagate(const Eigen::Vector3d& body_rate, double dt, double rate_sigma);
  // A unit direction measured in the body frame whose world direction is known, with sigma
  // (rad per axis). Returns false (no correction) when the innovation exceeds gate_sigmas.
  bool correct(const Eigen::Vector3d& measured_body, const Eigen::Vector3d& reference_world,
               double sigma_rad, double gate_sigmas);

  const Eigen::Quaterniond& orientation() const { return q_; }
  // The error's covariance turned into the world frame (rad^2).
  Eigen::Matrix3d world_covariance() const;

  // The orientation that takes two world directions onto their body-frame measurements
  // (TRIAD: the first is kept exactly, the second fixes the rotation about it).
  static Eigen::Quaterniond from_directions(const Eigen::Vector3d& first_body,
                                            const Eigen::Vector3d& first_world,
                                            const Eigen::Vector3d& second_body,
                                            const Eigen::Vector3d& second_world);

 private:
  Eigen::Quaterniond q_;
  Eigen::Matrix3d p_;
};

}  // namespace icosa::components::sensing::estimation
