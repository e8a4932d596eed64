#pragma once

#include <Eigen/Dense>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "components/sensing/estimation/base_face_detector.hpp"
#include "components/sensing/estimation/body_frame_imu.hpp"
#include "components/sensing/estimation/estimation_epoch.hpp"
#include "components/sensing/estimation/estimator_config.hpp"
#include "components/sensing/estimation/hull_geometry.hpp"
#include "components/sensing/estimation/orientation_filter.hpp"
#include "components/sensing/estimation/position_filter.hpp"
#include "components/sensing/estimation/robot_estimate.hpp"
#include "components/sensing/estimation/roll_odometry.hpp"
#include "components/sensing/estimation/sensor_health.hpp"

// The estimator's filters and bookkeeping, advanced one measurement epoch at a time, in
// measurement order. A plain value: StateEstimator copies it to look past its committed time.
namespace icosa::components::sensing::estimation {

class EstimatorCore {
 public:
  EstimatorCore(const sim::model::TensegrityModel& model, std::shared_ptr<const HullGeometry> hull,
                std::vector<Eigen::Quaterniond> mountings, const EstimatorConfig& config,
                const InitialPose& initial);

  void process(const Epoch& epoch);
  RobotEstimate estimate_at(double time_s) const;

 private:
  struct Cable {
    double rest_length_m = 0.0;
    double tension_n = 0.0;
    bool usable = false;
  };
  void record(const sim::sensors::EndCapSample& sample);
  void fuse_imus(const Epoch& epoch);
  void initialise(const std::vector<ImuInBody>& usable);
  void check_consistency(const std::vector<ImuInBody>& candidates,
                         const std::vector<ImuInBody>& usable);
  void correct_gravity(const std::vector<ImuInBody>& usable);
  void correct_field(const std::vector<ImuInBody>& usable);
  void update_contacts(double time_s, double dt);
  void check_switches(double dt);
  void update_position(double dt);
  void fuse_ranges(const Epoch& epoch);
  double edge_length(int a, int b) const;

  std::shared_ptr<const HullGeometry> hull_;
  std::vector<Eigen::Quaterniond> mountings_;
  EstimatorConfig config_;
  InitialPose initial_;
  std::map<std::pair<int, int>, int> muscle_between_;
  std::vector<double> stiffness_n_m_;
  std::vector<Cable> cables_;
  SensorHealth health_;
  BaseFaceDetector faces_;
  RollOdometry odometry_;
  std::optional<OrientationFilter> orientation_;
  std::optional<PositionFilter> position_;
  BaseFaceReading base_;
  std::array<bool, kEndCaps> pressed_{};
  Eigen::Vector3d body_rate_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  double imu_time_s_ = 0.0;
  double time_s_ = 0.0;
  bool started_ = false;
  std::vector<double> beacon_heard_s_;
};

}  // namespace icosa::components::sensing::estimation
