#include "components/world/topic_limits.hpp"

#include <string>

#include "icosa/msg/ground_truth.h"
#include "icosa/msg/muscle_state.h"
#include "sim/world/world_spec.hpp"

namespace icosa::components::world {
namespace {

std::string model_name(const sim::model::TensegrityModel& model) {
  std::string name = "model '" + model.name + "'";
  if (!model.source_file.empty()) name += " (" + model.source_file + ")";
  return name;
}

}  // namespace

void check_models_fit_topics(const sim::world::WorldSpec& spec,
                             const std::vector<std::uint32_t>& robot_ids,
                             const sim::config::YamlField& where) {
  for (std::size_t r = 0; r < spec.robots.size(); ++r) {
    const sim::model::TensegrityModel& model = spec.robots[r].model;
    const std::string robot =
        "robot " + std::to_string(r) +
        (r < robot_ids.size() ? " (robot_id " + std::to_string(robot_ids[r]) + ")" : "");
    if (model.nodes.size() > msg::ROD_END_COUNT) {
      where.fail(robot + ": its " + model_name(model) + " has " +
                 std::to_string(model.nodes.size()) + " nodes; ground_truth carries at most " +
                 std::to_string(msg::ROD_END_COUNT) + " rod ends (idl/ground_truth.idl)");
    }
    if (model.muscles.size() > msg::MUSCLE_COUNT) {
      where.fail(robot + ": its " + model_name(model) + " has " +
                 std::to_string(model.muscles.size()) +
                 " muscles; muscle_state and muscle_command carry at most " +
                 std::to_string(msg::MUSCLE_COUNT) + " (idl/muscle_state.idl)");
    }
  }
}

}  // namespace icosa::components::world
