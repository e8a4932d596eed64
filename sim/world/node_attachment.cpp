#include "sim/world/node_attachment.hpp"

#include <stdexcept>
#include <string>

namespace icosa::sim::world {

std::vector<NodeAttachment> attach_nodes(const model::TensegrityModel& model) {
  std::vector<NodeAttachment> nodes(model.nodes.size());
  for (std::size_t k = 0; k < model.rods.size(); ++k) {
    const model::RodSpec& rod = model.rods[k];
    const double half = 0.5 * distance(model.nodes[rod.node_a], model.nodes[rod.node_b]);
    nodes[rod.node_a] = {static_cast<int>(k), geometry::Vec3{-half, 0, 0}};
    nodes[rod.node_b] = {static_cast<int>(k), geometry::Vec3{half, 0, 0}};
  }
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes[n].rod < 0) {
      throw std::invalid_argument("model '" + model.name + "': node " + std::to_string(n) +
                                  " is on no rod (every node must be a rod end)");
    }
  }
  if (nodes.size() > 32 || model.rods.size() > 16) {
    throw std::invalid_argument("model '" + model.name + "': at most 16 rods and 32 nodes");
  }
  return nodes;
}

}  // namespace icosa::sim::world
