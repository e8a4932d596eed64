#pragma once

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "sim/model/tensegrity_model.hpp"

// The model's geometry as the estimator uses it: the centre of mass, the rods and the hull
// faces' outward normals in the model frame, faces by their nodes.
namespace icosa::components::sensing::estimation {

struct RodLayout {
  int node_a = 0, node_b = 1;
  Eigen::Vector3d direction;  // unit, from node_a to node_b
  Eigen::Vector3d centre;     // from the centre of mass
  double mass_kg = 1.0;
};

class HullGeometry {
 public:
  explicit HullGeometry(const sim::model::TensegrityModel& model);

  std::size_t node_count() const { return nodes_.size(); }
  std::size_t face_count() const { return faces_.size(); }
  // Node n relative to the centre of mass, in the model frame.
  const Eigen::Vector3d& node_from_centre(std::size_t n) const { return nodes_[n]; }
  std::size_t rod_count() const { return rods_.size(); }
  const RodLayout& rod(std::size_t r) const { return rods_[r]; }
  // The rod whose end node n is (-1: none).
  int rod_of_node(std::size_t n) const { return rod_of_node_[n]; }
  const std::array<int, 3>& face_nodes(std::size_t f) const { return faces_[f]; }
  const Eigen::Vector3d& face_normal(std::size_t f) const { return normals_[f]; }
  // The face whose three nodes are exactly `nodes` (any order), -1 when none is.
  int face_of(std::array<int, 3> nodes) const;
  // The face whose outward normal, turned by `orientation`, points most nearly down, and the
  // angle (rad) between them.
  std::pair<int, double> lowest_face(const Eigen::Quaterniond& orientation) const;
  // The number of nodes two faces share.
  int shared_nodes(std::size_t a, std::size_t b) const;

 private:
  std::vector<Eigen::Vector3d> nodes_;
  std::vector<RodLayout> rods_;
  std::vector<int> rod_of_node_;
  std::vector<std::array<int, 3>> faces_;
  std::vector<Eigen::Vector3d> normals_;
};

}  // namespace icosa::components::sensing::estimation
