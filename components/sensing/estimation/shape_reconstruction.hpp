#pragma once

#include <Eigen/Dense>
#include <vector>

#include "components/sensing/estimation/hull_geometry.hpp"
#include "sim/model/tensegrity_model.hpp"

// The robot's current shape from its sensors (the "state from tension sensors" that
// dissertation 5.2 leaves to future work): every rod's direction comes from its IMUs, every
// taut cable's length from its transducer and encoder (l = rest length + tension /
// stiffness), and the rods' centres follow by least squares over those lengths (Gauss-Newton
// on 18 unknowns; the centres' mean is the centre of mass, and a weak pull toward the rest
// shape keeps cables without a reading from leaving the problem open). The nodes it gives,
// relative to the centre of mass, are where the robot's weight and its motors have put them:
// a resting SUPERball sags some 5 cm below its rest shape.
namespace icosa::components::sensing::estimation {

class ShapeReconstruction {
 public:
  ShapeReconstruction(const sim::model::TensegrityModel& model, const HullGeometry& hull,
                      double prior_sigma_m);

  // `directions`: each rod's world direction (node_a to node_b, unit); `lengths`: each
  // muscle's length, <= 0 when unknown; `body`: the body orientation for the rest shape.
  // Returns each node's offset from the centre of mass, in the world frame.
  std::vector<Eigen::Vector3d> solve(const std::vector<Eigen::Vector3d>& directions,
                                     const std::vector<double>& lengths,
                                     const Eigen::Quaterniond& body) const;

 private:
  struct Cable {
    int rod_a, rod_b;
    double end_a, end_b;  // +half_length at node_b of its rod, -half_length at node_a
  };
  Cable cable_ends(int node_a, int node_b) const;

  const HullGeometry* hull_;
  std::vector<Cable> cables_;
  std::vector<double> half_length_;
  std::vector<double> mass_share_;  // of the robot's mass, per rod
  double prior_sigma_m_;
};

}  // namespace icosa::components::sensing::estimation
