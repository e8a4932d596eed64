#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "components/sensing/estimation/rotation_math.hpp"
#include "components/sensing/estimation/state_estimator.hpp"
#include "sim/sensors/mounting.hpp"
#include "sim/sensors/robot_sensors.hpp"
#include "sim/world/controller.hpp"
#include "sim/world/world.hpp"

// Runs the Simbody world with its sensor models at 100 Hz and feeds every estimator the same
// samples, scoring each against the world's truth (best_fit_orientation, centre of mass).
namespace icosa::components::sensing::estimation::testing {

inline std::vector<std::array<double, 4>> mountings_of(const sim::model::TensegrityModel& model) {
  std::vector<std::array<double, 4>> out;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    out.push_back(sim::sensors::imu_mounting(model, static_cast<int>(n)));
  }
  return out;
}

struct WorldScore {
  double orientation_sum_sq = 0.0, orientation_max_deg = 0.0, position_sum_sq = 0.0;
  double tilt_max_deg = 0.0;
  double velocity_sum_sq = 0.0;  // of the vertical alone: the error without the heading's
  int scored = 0, face_epochs = 0, face_matches = 0;
  RobotEstimate last;
  double orientation_rms_deg() const { return std::sqrt(orientation_sum_sq / std::max(1, scored)); }
  double position_rms_m() const { return std::sqrt(position_sum_sq / std::max(1, scored)); }
  double velocity_rms_m_s() const { return std::sqrt(velocity_sum_sq / std::max(1, scored)); }
  double face_agreement() const { return face_epochs ? double(face_matches) / face_epochs : 1.0; }
};

struct WorldDrive {
  double seconds = 3.0;
  double score_from_s = 1.0;
  sim::world::ControlFunction control;  // none: the motors hold
  std::function<bool(sim::sensors::EndCapSample&)> tamper;
  std::function<void(sim::sensors::BeaconRangeSample&)> tamper_ranges;
};

inline std::vector<WorldScore> drive_world(sim::world::World& world,
                                           sim::sensors::RobotSensors& sensors,
                                           std::vector<StateEstimator*> estimators,
                                           const WorldDrive& drive) {
  std::vector<WorldScore> scores(estimators.size());
  std::vector<double> targets = world.targets_m(0);
  int settled_face = -1;
  double face_since = 0.0;
  const int steps = static_cast<int>(std::lround(drive.seconds * 100.0));
  for (int k = 0; k <= steps; ++k) {
    const sim::world::RobotReading truth = world.read(0);
    const double t = truth.time_s;
    sensors.measure(world, 0);
    for (auto sample : sensors.take_end_caps(t)) {
      if (drive.tamper && !drive.tamper(sample)) continue;
      for (auto* e : estimators) e->add(sample);
    }
    for (auto ranges : sensors.take_beacon_ranges(t)) {
      if (drive.tamper_ranges) drive.tamper_ranges(ranges);
      for (auto* e : estimators) e->add(ranges);
    }
    if (truth.base_face != settled_face) face_since = t;
    settled_face = truth.base_face;
    for (std::size_t i = 0; i < estimators.size(); ++i) {
      const RobotEstimate e = estimators[i]->estimate_at(t);
      WorldScore& s = scores[i];
      s.last = e;
      if (t < drive.score_from_s) continue;
      const double q =
          angle_between(to_eigen(e.orientation), to_eigen(truth.orientation)) * 180.0 / M_PI;
      const double p = (to_eigen(e.position_m) - to_eigen(truth.centre_of_mass_m)).norm();
      s.orientation_sum_sq += q * q;
      s.orientation_max_deg = std::max(s.orientation_max_deg, q);
      const Eigen::Vector3d up(0, 0, 1);
      const Eigen::Vector3d est_up = to_eigen(e.orientation).conjugate() * up;
      const Eigen::Vector3d true_up = to_eigen(truth.orientation).conjugate() * up;
      s.tilt_max_deg =
          std::max(s.tilt_max_deg, std::acos(std::min(1.0, est_up.dot(true_up))) * 180.0 / M_PI);
      s.position_sum_sq += p * p;
      s.velocity_sum_sq += (to_eigen(e.velocity_m_s) - to_eigen(truth.velocity_m_s)).squaredNorm();
      ++s.scored;
      if (settled_face >= 0 && t - face_since > 0.5) {
        ++s.face_epochs;
        s.face_matches += e.base_face == settled_face ? 1 : 0;
      }
    }
    if (drive.control) {
      std::uint32_t mask = 0xFFFFFFu;
      drive.control(truth, targets, mask);
      world.set_targets(0, targets, mask);
    }
    world.advance(0.01);
  }
  return scores;
}

}  // namespace icosa::components::sensing::estimation::testing
