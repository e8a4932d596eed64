#include "components/sensing/estimation/orientation_filter.hpp"

#include "components/sensing/estimation/rotation_math.hpp"

namespace icosa::components::sensing::estimation {

OrientationFilter::OrientationFilter(const Eigen::Quaterniond& initial, double sigma_rad)
    : q_(initial.normalized()), p_(Eigen::Matrix3d::Identity() * sigma_rad * sigma_rad) {}

void OrientationFilter::propagate(const Eigen::Vector3d& body_rate, double dt, double rate_sigma) {
  if (dt <= 0.0) return;
  const Eigen::Vector3d turn = body_rate * dt;
  q_ = (q_ * rotation_exp(turn)).normalized();
  // The error in the new body frame is the old one turned back by the step.
  const Eigen::Matrix3d f = rotation_exp(-turn).toRotationMatrix();
  p_ = f * p_ * f.transpose() + Eigen::Matrix3d::Identity() * (rate_sigma * rate_sigma * dt * dt);
  p_ = 0.5 * (p_ + p_.transpose());
}

bool OrientationFilter::correct(const Eigen::Vector3d& measured_body,
                                const Eigen::Vector3d& reference_world, double sigma_rad,
                                double gate_sigmas) {
  const Eigen::Vector3d predicted = q_.conjugate() * reference_world.normalized();
  const Eigen::Vector3d innovation = measured_body.normalized() - predicted;
  // predicted(delta) = exp(-delta) R^T r ~ predicted + predicted x delta.
  const Eigen::Matrix3d h = skew(predicted);
  const Eigen::Matrix3d r = Eigen::Matrix3d::Identity() * sigma_rad * sigma_rad;
  const Eigen::Matrix3d s = h * p_ * h.transpose() + r;
  const Eigen::Matrix3d s_inv = s.inverse();
  if (innovation.dot(s_inv * innovation) > gate_sigmas * gate_sigmas) return false;
  const Eigen::Matrix<double, 3, 3> k = p_ * h.transpose() * s_inv;
  const Eigen::Vector3d delta = k * innovation;
  q_ = (q_ * rotation_exp(delta)).normalized();
  const Eigen::Matrix3d i_kh = Eigen::Matrix3d::Identity() - k * h;
  p_ = i_kh * p_ * i_kh.transpose() + k * r * k.transpose();  // Joseph form: stays symmetric
  p_ = 0.5 * (p_ + p_.transpose());
  return true;
}

Eigen::Matrix3d OrientationFilter::world_covariance() const {
  const Eigen::Matrix3d rot = q_.toRotationMatrix();
  return rot * p_ * rot.transpose();
}

Eigen::Quaterniond OrientationFilter::from_directions(const Eigen::Vector3d& first_body,
                                                      const Eigen::Vector3d& first_world,
                                                      const Eigen::Vector3d& second_body,
                                                      const Eigen::Vector3d& second_world) {
  const auto triad = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Eigen::Vector3d t1 = a.normalized();
    const Eigen::Vector3d t2 = t1.cross(b).normalized();
    Eigen::Matrix3d m;
    m.col(0) = t1;
    m.col(1) = t2;
    m.col(2) = t1.cross(t2);
    return m;
  };
  const Eigen::Matrix3d rot =
      triad(first_world, second_world) * triad(first_body, second_body).transpose();
  return Eigen::Quaterniond(rot).normalized();
}

}  // namespace icosa::components::sensing::estimation
