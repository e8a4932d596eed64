#pragma once

#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "components/sensing/estimation/hull_geometry.hpp"

// Position by the sequence of base faces (docs/estimation.md, "Odometry"). The world
// positions of the end caps on the ground (anchors) stay where they are while the robot
// rests and tips on them; when the settled base face changes to a face sharing an edge with
// the last one, the robot rolled over that edge, and the new face's third end cap lies where
// the face unfolds over the edge onto the ground. Any other change re-anchors the end caps
// from the orientation and the last centre. The centre follows from the anchors still lowest
// and the orientation.
namespace icosa::components::sensing::estimation {

class RollOdometry {
 public:
  // The length of the edge between two nodes now (e.g. from the cable tensions); the
  // model's distance when it returns a value <= 0.
  using EdgeLength = std::function<double(int, int)>;

  RollOdometry(const HullGeometry& hull, double ground_z_m);

  // Anchors the lowest end caps of a robot whose centre is at (x, y), its height from them.
  void start(double x_m, double y_m, const Eigen::Quaterniond& orientation);
  // One epoch: `face` is the settled base face (-1: none). Returns the centre's move since the
  // last epoch (zero when it re-anchored).
  Eigen::Vector3d update(int face, const Eigen::Quaterniond& orientation,
                         const EdgeLength& edge_length);

  const Eigen::Vector3d& centre() const { return centre_; }
  int rolls() const { return rolls_; }

 private:
  struct Anchor {
    int node = -1;
    Eigen::Vector3d position_m;
  };
  void anchor_face(int face, const Eigen::Quaterniond& orientation);
  void unfold(int face, const EdgeLength& edge_length);
  Eigen::Vector3d centre_from_anchors(const Eigen::Quaterniond& orientation) const;
  double model_distance(int a, int b) const;

  const HullGeometry* hull_;
  double ground_z_m_;
  std::vector<Anchor> anchors_;
  int face_ = -1;  // the last settled base face
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  int rolls_ = 0;
};

}  // namespace icosa::components::sensing::estimation
