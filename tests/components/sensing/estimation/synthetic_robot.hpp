#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "components/sensing/estimation/hull_geometry.hpp"
#include "components/sensing/estimation/rotation_math.hpp"
#include "sim/model/tensegrity_model.hpp"
#include "sim/sensors/end_cap_sample.hpp"

// A rigid SUPERball moved along a scripted pose, and what its end caps would measure: exact
// readings (specific force from the second derivative of each end cap's path, the rate, the
// field) turned into each IMU's frame, plus Gaussian noise. The ground truth of the tests that
// do not need the Simbody world.
namespace icosa::components::sensing::estimation::testing {

struct Pose {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body in world
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();                 // centre of mass
};
using Trajectory = std::function<Pose(double)>;

struct SyntheticNoise {
  double gyro = 6e-4, accelerometer = 0.03, magnetometer = 0.3, tension = 0.05, range = 0.1;
};

// Mountings unlike any the model suggests: each IMU turned its own way, so a test passes only
// if the estimator turns readings through them.
inline std::vector<std::array<double, 4>> test_mountings(std::size_t nodes) {
  std::vector<std::array<double, 4>> out;
  for (std::size_t n = 0; n < nodes; ++n) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(1.0 + n, 2.0 - 0.3 * n, 0.5 * n - 1.0).normalized();
    out.push_back(to_array(Eigen::Quaterniond(Eigen::AngleAxisd(0.4 + 0.5 * n, axis))));
  }
  return out;
}

class SyntheticRobot {
 public:
  SyntheticRobot(const sim::model::TensegrityModel& model, Trajectory trajectory,
                 std::uint32_t seed, SyntheticNoise noise = {})
      : model_(model),
        hull_(model),
        mountings_(test_mountings(model.nodes.size())),
        trajectory_(std::move(trajectory)),
        noise_(noise),
        random_(seed) {
    for (std::size_t m = 0; m < model.muscles.size(); ++m) {
      for (int node : {model.muscles[m].node_a, model.muscles[m].node_b}) {
        auto& slots = carried_[node];
        if (slots.size() < 2) {
          slots.push_back(static_cast<int>(m));
          break;
        }
      }
    }
  }

  const std::vector<std::array<double, 4>>& mountings() const { return mountings_; }
  Pose pose(double t) const { return trajectory_(t); }
  Eigen::Vector3d node(std::size_t n, double t) const {
    const Pose p = trajectory_(t);
    return p.centre + p.orientation * hull_.node_from_centre(n);
  }
  double radius() const { return model_.rods.front().radius_m; }

  sim::sensors::EndCapSample sample(std::size_t n, double t) {
    sim::sensors::EndCapSample s;
    s.end_cap = static_cast<std::uint32_t>(n);
    s.time_s = t;
    const Pose p = trajectory_(t);
    const Eigen::Quaterniond sensor = p.orientation * to_eigen(mountings_[n]);
    const double h = 1e-3;
    const Eigen::Vector3d accel = (node(n, t + h) - 2.0 * node(n, t) + node(n, t - h)) / (h * h);
    const Eigen::Quaterniond turn =
        trajectory_(t + h).orientation * trajectory_(t - h).orientation.conjugate();
    const Eigen::AngleAxisd aa(turn);
    const Eigen::Vector3d rate_world = aa.axis() * aa.angle() / (2.0 * h);
    s.imu.specific_force_m_s2 = to_vec3(sensor.conjugate() * (accel + Eigen::Vector3d(0, 0, 9.81)) +
                                        gauss(noise_.accelerometer));
    s.imu.angular_rate_rad_s = to_vec3(sensor.conjugate() * rate_world + gauss(noise_.gyro));
    s.imu.magnetic_field_ut = to_vec3(sensor.conjugate() * Eigen::Vector3d(20.0, 0.0, -44.0) +
                                      gauss(noise_.magnetometer));
    s.contact = node(n, t).z() < radius() + 2e-3;
    const auto& slots = carried_[n];
    for (std::size_t c = 0; c < slots.size() && c < 2; ++c) {
      const auto& muscle = model_.muscles[slots[c]];
      const double length =
          (hull_.node_from_centre(muscle.node_a) - hull_.node_from_centre(muscle.node_b)).norm();
      s.cables[c].muscle = slots[c];
      s.cables[c].rest_length_m = muscle.rest_length_m;
      s.cables[c].tension_n =
          muscle.stiffness_n_m * (length - muscle.rest_length_m) + gauss1(noise_.tension);
    }
    return s;
  }

  sim::sensors::BeaconRangeSample ranges(std::size_t n, double t,
                                         const std::vector<Eigen::Vector3d>& beacons) {
    sim::sensors::BeaconRangeSample s;
    s.end_cap = static_cast<std::uint32_t>(n);
    s.time_s = t;
    for (std::size_t b = 0; b < beacons.size(); ++b) {
      s.ranges.push_back(
          {static_cast<std::uint32_t>(b), (node(n, t) - beacons[b]).norm() + gauss1(noise_.range)});
    }
    return s;
  }

 private:
  Eigen::Vector3d gauss(double sigma) { return {gauss1(sigma), gauss1(sigma), gauss1(sigma)}; }
  double gauss1(double sigma) {
    return sigma > 0.0 ? std::normal_distribution<double>(0.0, sigma)(random_) : 0.0;
  }

  sim::model::TensegrityModel model_;
  HullGeometry hull_;
  std::vector<std::array<double, 4>> mountings_;
  Trajectory trajectory_;
  SyntheticNoise noise_;
  std::mt19937_64 random_;
  std::array<std::vector<int>, 12> carried_{};
};

}  // namespace icosa::components::sensing::estimation::testing
