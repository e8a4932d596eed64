#pragma once

#include <Eigen/Dense>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "components/sensing/estimation/base_face_detector.hpp"
#include "components/sensing/estimation/body_fit.hpp"
#include "components/sensing/estimation/body_frame_imu.hpp"
#include "components/sensing/estimation/estimation_epoch.hpp"
#include "components/sensing/estimation/estimator_config.hpp"
#include "components/sensing/estimation/hull_geometry.hpp"
#include "components/sensing/estimation/position_filter.hpp"
#include "components/sensing/estimation/robot_estimate.hpp"
#include "components/sensing/estimation/rod_tracker.hpp"
#include "components/sensing/estimation/roll_odometry.hpp"
#include "components/sensing/estimation/sensor_health.hpp"
#include "components/sensing/estimation/shape_reconstruction.hpp"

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
  using RodImus = std::vector<std::vector<ImuInBody>>;  // per rod
  void record(const sim::sensors::EndCapSample& sample);
  void fuse_imus(const Epoch& epoch);
  void check_pair(const std::vector<ImuInBody>& pair, std::size_t rod, double dt);
  // Updates the end cap's quiet specific force (restarted when not quiet).
  // `allowance`: how far apart (rad) the rod's turning may set its ends' forces now.
  void average_force(const ImuInBody& imu, double dt, bool quiet, double allowance);
  double body_residual(const ImuInBody& imu, std::size_t rod) const;
  void fit_body_to_rods();
  void reconstruct_shape();
  RodContext rod_context() const;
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
  std::vector<std::pair<int, int>> cable_nodes_;
  std::vector<Cable> cables_;
  SensorHealth health_;
  BaseFaceDetector faces_;
  RollOdometry odometry_;
  std::vector<RodTracker> rods_;
  ShapeReconstruction shape_;
  std::vector<Eigen::Vector3d> levers_;  // the nodes now, from the centre of mass (world)
  // The body: the rods' fit, once enough rods are tracked.
  bool body_ready_ = false;
  Eigen::Quaterniond body_ = Eigen::Quaterniond::Identity();
  Eigen::Matrix3d body_covariance_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d body_rate_world_ = Eigen::Vector3d::Zero();
  std::optional<PositionFilter> position_;
  BaseFaceReading base_;
  std::array<bool, kEndCaps> pressed_{};
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  double imu_time_s_ = 0.0;
  // An end cap's specific force (body frame) averaged while the robot is quiet, and for how
  // long (negative: not quiet).
  struct QuietForce {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    double allowance = 0.0;  // the turning's allowance, averaged the same way
    double age_s = -1.0;
  };
  std::array<QuietForce, kEndCaps> quiet_force_{};
  double time_s_ = 0.0;
  bool started_ = false;
  std::vector<double> beacon_heard_s_;
};

}  // namespace icosa::components::sensing::estimation
