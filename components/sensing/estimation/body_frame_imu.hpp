#pragma once

#include <Eigen/Dense>
#include <vector>

#include "sim/sensors/end_cap_sample.hpp"

// The end caps' IMU readings turned through each IMU's mounting into the model frame as its
// rod sees it, and their means: both IMUs of a rod then measure the same rate and field, and
// the same specific force at the rod's centre, apart from noise (the spread).
namespace icosa::components::sensing::estimation {

struct ImuInBody {
  std::size_t end_cap = 0;
  Eigen::Vector3d rate;   // rad/s
  Eigen::Vector3d force;  // specific force, m/s^2
  Eigen::Vector3d field;  // uT
};

// `mountings[n]`: end cap n's IMU frame in the model frame.
ImuInBody imu_in_body(const sim::sensors::EndCapSample& sample,
                      const std::vector<Eigen::Quaterniond>& mountings);

// The mean of one quantity over a set of IMUs, and its spread: the mean squared distance of
// the members from it (summed over the axes).
struct VectorMean {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double spread_sq = 0.0;
  int count = 0;
};
VectorMean mean_of(const std::vector<ImuInBody>& imus, Eigen::Vector3d ImuInBody::*quantity);

}  // namespace icosa::components::sensing::estimation
