#include "components/sensing/estimation/shape_reconstruction.hpp"

#include <cmath>

namespace icosa::components::sensing::estimation {
namespace {

constexpr int kIterations = 3;
constexpr double kLengthSigma_m = 0.002;  // a cable's length: tension noise / k, encoder homing
constexpr double kMeanSigma_m = 1e-4;     // the centres' mean is the centre of mass

}  // namespace

ShapeReconstruction::ShapeReconstruction(const sim::model::TensegrityModel& model,
                                         const HullGeometry& hull, double prior_sigma_m)
    : hull_(&hull), prior_sigma_m_(prior_sigma_m) {
  for (std::size_t r = 0; r < hull.rod_count(); ++r) {
    const auto& rod = hull.rod(r);
    half_length_.push_back(
        0.5 * (hull.node_from_centre(rod.node_b) - hull.node_from_centre(rod.node_a)).norm());
  }
  double mass = 0.0;
  for (std::size_t r = 0; r < hull.rod_count(); ++r) mass += hull.rod(r).mass_kg;
  for (std::size_t r = 0; r < hull.rod_count(); ++r)
    mass_share_.push_back(hull.rod(r).mass_kg / mass);
  for (const auto& muscle : model.muscles)
    cables_.push_back(cable_ends(muscle.node_a, muscle.node_b));
}

ShapeReconstruction::Cable ShapeReconstruction::cable_ends(int node_a, int node_b) const {
  const auto end = [&](int node, int& rod) {
    rod = hull_->rod_of_node(node);
    return hull_->rod(rod).node_b == node ? half_length_[rod] : -half_length_[rod];
  };
  Cable cable{};
  cable.end_a = end(node_a, cable.rod_a);
  cable.end_b = end(node_b, cable.rod_b);
  return cable;
}

std::vector<Eigen::Vector3d> ShapeReconstruction::solve(
    const std::vector<Eigen::Vector3d>& directions, const std::vector<double>& lengths,
    const Eigen::Quaterniond& body) const {
  const int rods = static_cast<int>(hull_->rod_count());
  Eigen::VectorXd x(3 * rods), rest(3 * rods);
  for (int r = 0; r < rods; ++r) rest.segment<3>(3 * r) = body * hull_->rod(r).centre;
  x = rest;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(3 * rods, 3 * rods);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(3 * rods);
    // The pull toward the rest shape, and the centres' mean at zero.
    normal.diagonal().array() += 1.0 / (prior_sigma_m_ * prior_sigma_m_);
    gradient += (x - rest) / (prior_sigma_m_ * prior_sigma_m_);
    Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(3, 3 * rods);
    for (int r = 0; r < rods; ++r)
      mean.block<3, 3>(0, 3 * r) = Eigen::Matrix3d::Identity() * mass_share_[r];
    normal += mean.transpose() * mean / (kMeanSigma_m * kMeanSigma_m);
    gradient += mean.transpose() * (mean * x) / (kMeanSigma_m * kMeanSigma_m);
    for (std::size_t m = 0; m < cables_.size(); ++m) {
      if (lengths[m] <= 0.0) continue;
      const Cable& c = cables_[m];
      const Eigen::Vector3d span = x.segment<3>(3 * c.rod_b) + c.end_b * directions[c.rod_b] -
                                   x.segment<3>(3 * c.rod_a) - c.end_a * directions[c.rod_a];
      const double length = span.norm();
      if (length < 1e-6) continue;
      const Eigen::RowVector3d j = span.transpose() / length;  // d length / d centre_b
      const double w = 1.0 / (kLengthSigma_m * kLengthSigma_m), residual = length - lengths[m];
      const int a = 3 * c.rod_a, b = 3 * c.rod_b;
      normal.block<3, 3>(a, a) += w * j.transpose() * j;
      normal.block<3, 3>(b, b) += w * j.transpose() * j;
      normal.block<3, 3>(a, b) -= w * j.transpose() * j;
      normal.block<3, 3>(b, a) -= w * j.transpose() * j;
      gradient.segment<3>(b) += w * residual * j.transpose();
      gradient.segment<3>(a) -= w * residual * j.transpose();
    }
    x -= normal.ldlt().solve(gradient);
  }
  std::vector<Eigen::Vector3d> nodes(hull_->node_count(), Eigen::Vector3d::Zero());
  for (int r = 0; r < rods; ++r) {
    const auto& rod = hull_->rod(r);
    nodes[rod.node_a] = x.segment<3>(3 * r) - half_length_[r] * directions[r];
    nodes[rod.node_b] = x.segment<3>(3 * r) + half_length_[r] * directions[r];
  }
  return nodes;
}

}  // namespace icosa::components::sensing::estimation
