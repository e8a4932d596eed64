#include "components/sensing/estimation/roll_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace icosa::components::sensing::estimation {
namespace {

// The anchors that carry the robot now are the lowest (the edge a tipping robot pivots on, or
// the whole base): each counts with a weight that falls off with its height above the lowest
// (Gaussian, this sigma), so an end cap lifting off fades out instead of dropping out.
constexpr double kPivotBand_m = 0.05;
constexpr double kLiftSigma_m = 0.005;

}  // namespace

RollOdometry::RollOdometry(const HullGeometry& hull, double ground_z_m)
    : hull_(&hull), ground_z_m_(ground_z_m) {}

void RollOdometry::start(double x_m, double y_m, const Eigen::Quaterniond& orientation) {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t n = 0; n < hull_->node_count(); ++n) {
    lowest = std::min(lowest, (orientation * hull_->node_from_centre(n)).z());
  }
  centre_ = Eigen::Vector3d(x_m, y_m, ground_z_m_ - lowest);
  anchors_.clear();
  for (std::size_t n = 0; n < hull_->node_count(); ++n) {
    const Eigen::Vector3d at = centre_ + orientation * hull_->node_from_centre(n);
    if (at.z() - ground_z_m_ < kPivotBand_m) anchors_.push_back({static_cast<int>(n), at});
  }
  face_ = -1;
}

double RollOdometry::model_distance(int a, int b) const {
  return (hull_->node_from_centre(a) - hull_->node_from_centre(b)).norm();
}

void RollOdometry::anchor_face(int face, const Eigen::Quaterniond& orientation) {
  anchors_.clear();
  for (int n : hull_->face_nodes(face)) {
    Eigen::Vector3d at = centre_ + orientation * hull_->node_from_centre(n);
    at.z() = ground_z_m_;
    anchors_.push_back({n, at});
  }
}

void RollOdometry::unfold(int face, const EdgeLength& edge_length) {
  const auto find = [&](int node) {
    return std::find_if(anchors_.begin(), anchors_.end(),
                        [&](const Anchor& a) { return a.node == node; });
  };
  std::vector<Anchor> kept;
  int fresh = -1;
  for (int n : hull_->face_nodes(face)) {
    const auto it = find(n);
    if (it != anchors_.end())
      kept.push_back(*it);
    else
      fresh = n;
  }
  const auto old_third = std::find_if(anchors_.begin(), anchors_.end(), [&](const Anchor& a) {
    return a.node != kept[0].node && a.node != kept[1].node;
  });
  const auto length = [&](int a, int b) {
    const double measured = edge_length ? edge_length(a, b) : 0.0;
    return measured > 0.0 ? measured : model_distance(a, b);
  };
  // In the ground plane: the new end cap lies across the edge from the old third one, at its
  // two edge lengths from the edge's end caps.
  const Eigen::Vector3d a = kept[0].position_m, b = kept[1].position_m;
  Eigen::Vector3d along = b - a;
  along.z() = 0.0;
  const double base = std::max(along.norm(), 1e-6);
  along /= base;
  Eigen::Vector3d side(-along.y(), along.x(), 0.0);
  if (old_third != anchors_.end() && side.dot(old_third->position_m - a) > 0.0) side = -side;
  const double da = length(kept[0].node, fresh), db = length(kept[1].node, fresh);
  const double x = (da * da - db * db + base * base) / (2.0 * base);
  const double y = std::sqrt(std::max(0.0, da * da - x * x));
  Eigen::Vector3d at = a + x * along + y * side;
  at.z() = ground_z_m_;
  kept.push_back({fresh, at});
  anchors_ = kept;
  ++rolls_;
}

Eigen::Vector3d RollOdometry::centre_from_anchors(const Eigen::Quaterniond& orientation) const {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Anchor& anchor : anchors_) {
    lowest = std::min(lowest, (orientation * hull_->node_from_centre(anchor.node)).z());
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weights = 0.0;
  for (const Anchor& anchor : anchors_) {
    const Eigen::Vector3d lever = orientation * hull_->node_from_centre(anchor.node);
    const double lift = (lever.z() - lowest) / kLiftSigma_m;
    const double weight = std::exp(-0.5 * lift * lift);
    sum += weight * (anchor.position_m - lever);
    weights += weight;
  }
  return weights > 0.0 ? Eigen::Vector3d(sum / weights) : centre_;
}

Eigen::Vector3d RollOdometry::update(int face, const Eigen::Quaterniond& orientation,
                                     const EdgeLength& edge_length) {
  bool moved_anchors = false;
  if (face >= 0 && face != face_) {
    if (face_ >= 0 && hull_->shared_nodes(face, face_) == 2 && anchors_.size() == 3) {
      unfold(face, edge_length);
    } else {
      anchor_face(face, orientation);
      moved_anchors = true;
    }
    face_ = face;
  }
  if (anchors_.empty()) return Eigen::Vector3d::Zero();
  if (moved_anchors) {
    // Re-anchored from the centre itself: put the anchors where the centre is, no move.
    const Eigen::Vector3d offset = centre_ - centre_from_anchors(orientation);
    for (Anchor& anchor : anchors_) anchor.position_m += offset;
    return Eigen::Vector3d::Zero();
  }
  const Eigen::Vector3d now = centre_from_anchors(orientation);
  const Eigen::Vector3d move = now - centre_;
  centre_ = now;
  return move;
}

}  // namespace icosa::components::sensing::estimation
