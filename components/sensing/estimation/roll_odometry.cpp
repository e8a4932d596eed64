#include "components/sensing/estimation/roll_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace icosa::components::sensing::estimation {
namespace {

// An anchor's weight falls off with its end cap's height above the lowest anchored one
// (Gaussian, this sigma): the end caps carrying the robot pin it, one lifting off or hovering
// before touch-down floats with the shape instead.
constexpr double kLiftSigma_m = 0.005;
constexpr double kStartBand_m = 0.05;  // the end caps taken as on the ground at the start

}  // namespace

RollOdometry::RollOdometry(const HullGeometry& hull, double ground_z_m)
    : hull_(&hull), ground_z_m_(ground_z_m) {}

void RollOdometry::start(double x_m, double y_m, const Levers& levers) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& lever : levers) lowest = std::min(lowest, lever.z());
  centre_ = Eigen::Vector3d(x_m, y_m, ground_z_m_ - lowest);
  anchors_.clear();
  for (std::size_t n = 0; n < levers.size(); ++n) {
    if (levers[n].z() - lowest > kStartBand_m) continue;
    Eigen::Vector3d at = centre_ + levers[n];
    at.z() = ground_z_m_;
    anchors_.push_back({static_cast<int>(n), at});
  }
  face_ = -1;
}

std::vector<double> RollOdometry::weights(const std::vector<Anchor>& anchors,
                                          const Levers& levers) const {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Anchor& anchor : anchors) lowest = std::min(lowest, levers[anchor.node].z());
  std::vector<double> out;
  for (const Anchor& anchor : anchors) {
    const double lift = (levers[anchor.node].z() - lowest) / kLiftSigma_m;
    out.push_back(std::exp(-0.5 * lift * lift));
  }
  return out;
}

Eigen::Vector3d RollOdometry::update(int face, const std::vector<bool>& touching,
                                     const Levers& levers) {
  if (face >= 0 && face != face_) {
    if (face_ >= 0 && hull_->shared_nodes(face, face_) == 2) ++rolls_;
    face_ = face;
  }
  // Let go of the end caps that left the ground; the others carry the centre.
  std::erase_if(anchors_, [&](const Anchor& a) { return !touching[a.node]; });
  const Eigen::Vector3d before = centre_;
  if (!anchors_.empty()) {
    const std::vector<double> w = weights(anchors_, levers);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double total = 0.0;
    for (std::size_t i = 0; i < anchors_.size(); ++i) {
      sum += w[i] * (anchors_[i].position_m - levers[anchors_[i].node]);
      total += w[i];
    }
    centre_ = sum / total;
    // An anchor off the ground floats with the shape until it bears down again.
    for (std::size_t i = 0; i < anchors_.size(); ++i) {
      Eigen::Vector3d floating = centre_ + levers[anchors_[i].node];
      floating.z() = ground_z_m_;
      anchors_[i].position_m = w[i] * anchors_[i].position_m + (1.0 - w[i]) * floating;
    }
  }
  // Touch-down: anchored where the shape puts it from the centre.
  for (std::size_t n = 0; n < touching.size() && n < levers.size(); ++n) {
    if (!touching[n]) continue;
    const bool anchored = std::any_of(anchors_.begin(), anchors_.end(), [&](const Anchor& a) {
      return a.node == static_cast<int>(n);
    });
    if (anchored) continue;
    Eigen::Vector3d at = centre_ + levers[n];
    at.z() = ground_z_m_;
    anchors_.push_back({static_cast<int>(n), at});
  }
  return centre_ - before;
}

}  // namespace icosa::components::sensing::estimation
