#include <gtest/gtest.h>

#include "components/sensing/estimation/shape_reconstruction.hpp"
#include "roll_script.hpp"

namespace icosa::components::sensing::estimation {
namespace {

sim::model::TensegrityModel model_for_shape() { return sim::model::load_model_preset("superball"); }

std::vector<double> lengths_of(const sim::model::TensegrityModel& model,
                               const std::vector<Eigen::Vector3d>& nodes) {
  std::vector<double> out;
  for (const auto& m : model.muscles) out.push_back((nodes[m.node_a] - nodes[m.node_b]).norm());
  return out;
}

std::vector<Eigen::Vector3d> directions_of(const HullGeometry& hull,
                                           const std::vector<Eigen::Vector3d>& nodes) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t r = 0; r < hull.rod_count(); ++r) {
    out.push_back((nodes[hull.rod(r).node_b] - nodes[hull.rod(r).node_a]).normalized());
  }
  return out;
}

// The rest shape turned: the reconstruction gives it back from its lengths and directions.
TEST(ShapeReconstruction, TheRestShapeFromItsLengthsAndDirections) {
  const auto model = model_for_shape();
  const HullGeometry hull(model);
  const ShapeReconstruction shape(model, hull, 0.2);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 2, 3).normalized()));
  const auto truth = testing::rigid_levers(hull, q);
  const auto nodes = shape.solve(directions_of(hull, truth), lengths_of(model, truth), q);
  for (std::size_t n = 0; n < nodes.size(); ++n) EXPECT_LT((nodes[n] - truth[n]).norm(), 1e-6) << n;
}

// A deformed shape (two rods moved and turned): recovered from lengths and directions,
// though the rest shape it starts from is 10 cm off.
TEST(ShapeReconstruction, ADeformedShapeFromItsLengthsAndDirections) {
  const auto model = model_for_shape();
  const HullGeometry hull(model);
  const ShapeReconstruction shape(model, hull, 0.2);
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  auto truth = testing::rigid_levers(hull, q);
  const Eigen::Quaterniond bend(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()));
  for (int n : {0, 1}) truth[n] = bend * truth[n] + Eigen::Vector3d(0, 0, -0.08);
  for (int n : {8, 9}) truth[n] += Eigen::Vector3d(0.05, 0, 0);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : truth) centroid += p / 12.0;
  for (auto& p : truth) p -= centroid;
  const auto nodes = shape.solve(directions_of(hull, truth), lengths_of(model, truth), q);
  for (std::size_t n = 0; n < nodes.size(); ++n) EXPECT_LT((nodes[n] - truth[n]).norm(), 1e-4) << n;
}

}  // namespace
}  // namespace icosa::components::sensing::estimation
