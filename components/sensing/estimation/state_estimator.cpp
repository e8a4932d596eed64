#include "components/sensing/estimation/state_estimator.hpp"

#include <memory>
#include <stdexcept>

#include "components/sensing/estimation/rotation_math.hpp"

namespace icosa::components::sensing::estimation {
namespace {

std::vector<Eigen::Quaterniond> to_quaternions(const sim::model::TensegrityModel& model,
                                               const std::vector<std::array<double, 4>>& mounts) {
  if (mounts.size() != model.nodes.size() || model.nodes.size() > kEndCaps) {
    throw std::invalid_argument("state estimator: one IMU mounting per node, at most 12 nodes");
  }
  std::vector<Eigen::Quaterniond> out;
  for (const auto& q : mounts) out.push_back(to_eigen(q));
  return out;
}

}  // namespace

StateEstimator::StateEstimator(const sim::model::TensegrityModel& model,
                               const std::vector<std::array<double, 4>>& imu_mountings,
                               const EstimatorConfig& config, const InitialPose& initial)
    : config_(config),
      core_(model, std::make_shared<const HullGeometry>(model),
            to_quaternions(model, imu_mountings), config, initial) {}

void StateEstimator::add(const sim::sensors::EndCapSample& sample) { buffer_.add(sample); }
void StateEstimator::add(const sim::sensors::BeaconRangeSample& sample) { buffer_.add(sample); }

RobotEstimate StateEstimator::estimate_at(double time_s) {
  for (const Epoch& epoch : buffer_.take_until(time_s - config_.latency_s)) core_.process(epoch);
  // What came within the latency window counts for this estimate only: a late sample of it
  // may still arrive.
  EstimatorCore ahead = core_;
  for (const Epoch& epoch : buffer_.peek_until(time_s)) ahead.process(epoch);
  return ahead.estimate_at(time_s);
}

}  // namespace icosa::components::sensing::estimation
