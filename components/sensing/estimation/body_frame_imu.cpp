#include "components/sensing/estimation/body_frame_imu.hpp"

#include "components/sensing/estimation/rotation_math.hpp"

namespace icosa::components::sensing::estimation {

ImuInBody imu_in_body(const sim::sensors::EndCapSample& sample,
                      const std::vector<Eigen::Quaterniond>& mountings) {
  const Eigen::Quaterniond& mount = mountings.at(sample.end_cap);
  return ImuInBody{sample.end_cap, mount * to_eigen(sample.imu.angular_rate_rad_s),
                   mount * to_eigen(sample.imu.specific_force_m_s2),
                   mount * to_eigen(sample.imu.magnetic_field_ut)};
}

namespace {

VectorMean mean_skipping(const std::vector<ImuInBody>& imus, Eigen::Vector3d ImuInBody::*quantity,
                         std::size_t skip) {
  VectorMean out;
  for (std::size_t i = 0; i < imus.size(); ++i) {
    if (i == skip) continue;
    out.mean += imus[i].*quantity;
    ++out.count;
  }
  if (out.count == 0) return out;
  out.mean /= out.count;
  for (std::size_t i = 0; i < imus.size(); ++i) {
    if (i != skip) out.spread_sq += (imus[i].*quantity - out.mean).squaredNorm();
  }
  out.spread_sq /= out.count;
  return out;
}

}  // namespace

VectorMean mean_of(const std::vector<ImuInBody>& imus, Eigen::Vector3d ImuInBody::*quantity) {
  return mean_skipping(imus, quantity, imus.size());
}

}  // namespace icosa::components::sensing::estimation
