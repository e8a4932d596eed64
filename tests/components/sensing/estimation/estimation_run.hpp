#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <vector>

#include "components/sensing/estimation/rotation_math.hpp"
#include "components/sensing/estimation/state_estimator.hpp"
#include "synthetic_robot.hpp"

// Drives a StateEstimator with a SyntheticRobot's samples at 100 Hz and scores it against
// the robot's true pose.
namespace icosa::components::sensing::estimation::testing {

struct RunOptions {
  double duration_s = 3.0;
  double score_from_s = 0.5;  // errors count from here on
  std::vector<Eigen::Vector3d> beacons;
  // Changes a sample before it is sent; false drops it.
  std::function<bool(sim::sensors::EndCapSample&)> tamper;
  std::function<bool(sim::sensors::BeaconRangeSample&)> tamper_ranges;
};

struct RunResult {
  double orientation_rms_deg = 0.0, orientation_max_deg = 0.0;
  double position_rms_m = 0.0, position_max_m = 0.0;
  double angular_velocity_rms = 0.0;
  double velocity_rms = 0.0;  // m/s
  RobotEstimate last;
  std::vector<RobotEstimate> estimates;
};

inline double orientation_error_deg(const RobotEstimate& e, const Pose& truth) {
  return angle_between(to_eigen(e.orientation), truth.orientation) * 180.0 / M_PI;
}

inline RunResult run_estimation(StateEstimator& estimator, SyntheticRobot& robot,
                                const RunOptions& options) {
  RunResult out;
  double sum_q = 0.0, sum_p = 0.0, sum_w = 0.0, sum_v = 0.0;
  int scored = 0;
  const int steps = static_cast<int>(std::lround(options.duration_s * 100.0));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * 0.01;
    for (std::size_t n = 0; n < 12; ++n) {
      sim::sensors::EndCapSample sample = robot.sample(n, t);
      if (!options.tamper || options.tamper(sample)) estimator.add(sample);
      if (!options.beacons.empty() && k % 10 == 0) {
        sim::sensors::BeaconRangeSample ranges = robot.ranges(n, t, options.beacons);
        if (!options.tamper_ranges || options.tamper_ranges(ranges)) estimator.add(ranges);
      }
    }
    const RobotEstimate e = estimator.estimate_at(t);
    out.estimates.push_back(e);
    out.last = e;
    if (t < options.score_from_s) continue;
    const Pose truth = robot.pose(t);
    const double q_err = orientation_error_deg(e, truth);
    const double p_err = (to_eigen(e.position_m) - truth.centre).norm();
    const Eigen::Quaterniond turn =
        robot.pose(t + 1e-3).orientation * robot.pose(t - 1e-3).orientation.conjugate();
    const Eigen::AngleAxisd aa(turn);
    const double w_err =
        (to_eigen(e.angular_velocity_rad_s) - aa.axis() * aa.angle() / 2e-3).norm();
    sum_q += q_err * q_err;
    sum_p += p_err * p_err;
    sum_w += w_err * w_err;
    const Eigen::Vector3d v_true =
        (robot.pose(t + 1e-3).centre - robot.pose(t - 1e-3).centre) / 2e-3;
    sum_v += (to_eigen(e.velocity_m_s) - v_true).squaredNorm();
    out.orientation_max_deg = std::max(out.orientation_max_deg, q_err);
    out.position_max_m = std::max(out.position_max_m, p_err);
    ++scored;
  }
  out.orientation_rms_deg = std::sqrt(sum_q / std::max(1, scored));
  out.position_rms_m = std::sqrt(sum_p / std::max(1, scored));
  out.angular_velocity_rms = std::sqrt(sum_w / std::max(1, scored));
  out.velocity_rms = std::sqrt(sum_v / std::max(1, scored));
  return out;
}

inline EstimatorConfig config_with_beacons(const std::vector<Eigen::Vector3d>& beacons) {
  EstimatorConfig config;
  for (const auto& b : beacons) config.beacons.push_back(Beacon{to_vec3(b)});
  return config;
}

}  // namespace icosa::components::sensing::estimation::testing
