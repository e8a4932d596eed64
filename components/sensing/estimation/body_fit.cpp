#include "components/sensing/estimation/body_fit.hpp"

#include <cmath>

namespace icosa::components::sensing::estimation {

Eigen::Quaterniond fit_rotation(const std::vector<Eigen::Vector3d>& model,
                                const std::vector<Eigen::Vector3d>& world,
                                const std::vector<double>& weights) {
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < model.size(); ++i) b += weights[i] * world[i] * model[i].transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return Eigen::Quaterniond(svd.matrixU() * fix * svd.matrixV().transpose()).normalized();
}

BodyFit fit_body(const std::vector<RodDirection>& rods) {
  BodyFit out;
  std::vector<Eigen::Vector3d> model, world;
  std::vector<double> weights;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  for (const RodDirection& rod : rods) {
    const double w = 1.0 / (rod.sigma_rad * rod.sigma_rad);
    model.push_back(rod.model);
    world.push_back(rod.world);
    weights.push_back(w);
    // A direction fixes the two turns across it, not the one about it.
    information += w * (Eigen::Matrix3d::Identity() - rod.world * rod.world.transpose());
  }
  Eigen::FullPivLU<Eigen::Matrix3d> lu(information);
  if (rods.size() < 2 || lu.rank() < 3) return out;
  out.orientation = fit_rotation(model, world, weights);
  out.covariance = lu.inverse();
  out.ok = true;
  return out;
}

Eigen::Vector3d body_rate(const std::vector<RodRate>& rods) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const RodRate& rod : rods) {
    const Eigen::Matrix3d across =
        Eigen::Matrix3d::Identity() - rod.direction * rod.direction.transpose();
    a += rod.weight * across;
    rhs += rod.weight * across * rod.rate;
  }
  Eigen::FullPivLU<Eigen::Matrix3d> lu(a);
  return lu.rank() < 3 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(lu.solve(rhs));
}

}  // namespace icosa::components::sensing::estimation
