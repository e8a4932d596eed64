#include "components/sensing/estimation/position_filter.hpp"

namespace icosa::components::sensing::estimation {

PositionFilter::PositionFilter(const Eigen::Vector3d& initial, double sigma_m)
    : p_(initial), cov_(Eigen::Matrix3d::Identity() * sigma_m * sigma_m) {}

void PositionFilter::predict(const Eigen::Vector3d& move, double sigma_m) {
  p_ += move;
  cov_ += Eigen::Matrix3d::Identity() * sigma_m * sigma_m;
}

bool PositionFilter::correct_range(const Eigen::Vector3d& lever, const Eigen::Vector3d& beacon,
                                   double range_m, double sigma_m, double gate_sigmas) {
  const Eigen::Vector3d offset = p_ + lever - beacon;
  const double predicted = offset.norm();
  if (predicted < 1e-6) return false;
  const Eigen::RowVector3d h = offset.transpose() / predicted;
  const double s = (h * cov_ * h.transpose())(0, 0) + sigma_m * sigma_m;
  const double innovation = range_m - predicted;
  if (innovation * innovation > gate_sigmas * gate_sigmas * s) return false;
  const Eigen::Vector3d k = cov_ * h.transpose() / s;
  p_ += k * innovation;
  const Eigen::Matrix3d i_kh = Eigen::Matrix3d::Identity() - k * h;
  cov_ = i_kh * cov_ * i_kh.transpose() + k * (sigma_m * sigma_m) * k.transpose();
  cov_ = 0.5 * (cov_ + cov_.transpose());
  return true;
}

}  // namespace icosa::components::sensing::estimation
