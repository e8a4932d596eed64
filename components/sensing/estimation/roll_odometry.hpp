#pragma once

#include <Eigen/Dense>
#include <vector>

#include "components/sensing/estimation/hull_geometry.hpp"

// Position by rolling (docs/estimation.md, "Odometry"): the end caps on the ground do not
// slide, so their world positions (anchors) stay where they touched down, and the centre is
// where the current shape puts it from them: centre = anchor - lever, with the levers the
// nodes' offsets from the centre now (world frame, of the reconstructed shape), averaged over
// the anchors weighted by how near the ground each end cap is (one lifting off fades out). An
// end cap that touches down is anchored where the shape puts it from the others: for a roll
// over an edge of the base face this is the new face unfolded over the shared edge onto the
// ground; one that leaves the ground is let go. With no anchor left (a jump, a carried robot)
// the end caps touching next re-anchor from the last centre.
namespace icosa::components::sensing::estimation {

class RollOdometry {
 public:
  using Levers = std::vector<Eigen::Vector3d>;  // per node, world frame, from the centre

  RollOdometry(const HullGeometry& hull, double ground_z_m);

  // Anchors the lowest end caps of a robot whose centre is at (x, y), its height from them.
  void start(double x_m, double y_m, const Levers& levers);
  // One epoch: `touching` the end caps on the ground now, `face` the settled base face (-1:
  // none; it counts the rolls). Returns the centre's move since the last epoch.
  Eigen::Vector3d update(int face, const std::vector<bool>& touching, const Levers& levers);

  const Eigen::Vector3d& centre() const { return centre_; }
  // Settled base faces entered over an edge of the last one.
  int rolls() const { return rolls_; }

 private:
  struct Anchor {
    int node = -1;
    Eigen::Vector3d position_m;
  };
  std::vector<double> weights(const std::vector<Anchor>& anchors, const Levers& levers) const;

  const HullGeometry* hull_;
  double ground_z_m_;
  std::vector<Anchor> anchors_;
  int face_ = -1;  // the last settled base face
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  int rolls_ = 0;
};

}  // namespace icosa::components::sensing::estimation
