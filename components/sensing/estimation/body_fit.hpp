#pragma once

#include <Eigen/Dense>
#include <vector>

// The body orientation from the rods' (docs/estimation.md, "Orientation"). A rod spins freely
// about its own axis (its cables pull at its ends, on the axis; a rolling end cap turns it like
// a pencil), so only the rods' directions say how the body is turned: the body is the
// rotation that best takes the rods' model directions onto their estimated world directions
// (Wahba's problem, solved by SVD), and its rate the one whose components across the rods
// best match the rods' rates (their spin along themselves left out).
namespace icosa::components::sensing::estimation {

struct RodDirection {
  Eigen::Vector3d model;  // unit, in the model frame
  Eigen::Vector3d world;  // unit, estimated
  double sigma_rad = 0.01;
};

struct BodyFit {
  bool ok = false;  // false: fewer than two rods, or all parallel
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // world frame, rad^2
};
BodyFit fit_body(const std::vector<RodDirection>& rods);

// The rotation that best takes the model vectors onto the world ones (weighted least
// squares, Kabsch's SVD: the same optimum as Horn's quaternion form that
// sim::world::best_fit_orientation uses).
Eigen::Quaterniond fit_rotation(const std::vector<Eigen::Vector3d>& model,
                                const std::vector<Eigen::Vector3d>& world,
                                const std::vector<double>& weights);

struct RodRate {
  Eigen::Vector3d direction;  // unit, world
  Eigen::Vector3d rate;       // the rod's angular velocity, world
  double weight = 1.0;
};
// Least squares over the rods' rates across themselves; zero when they do not fix it.
Eigen::Vector3d body_rate(const std::vector<RodRate>& rods);

}  // namespace icosa::components::sensing::estimation
