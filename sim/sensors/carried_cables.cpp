#include <algorithm>
#include <stdexcept>
#include <string>

#include "sim/sensors/mounting.hpp"

namespace icosa::sim::sensors {
namespace {

// The muscles at each node, in index order.
std::vector<std::vector<int>> incident_muscles(const model::TensegrityModel& model) {
  std::vector<std::vector<int>> at(model.nodes.size());
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    at.at(model.muscles[m].node_a).push_back(static_cast<int>(m));
    at.at(model.muscles[m].node_b).push_back(static_cast<int>(m));
  }
  for (std::size_t n = 0; n < at.size(); ++n) {
    if (at[n].size() != 4) {
      throw std::invalid_argument("node " + std::to_string(n) + " of '" + model.name + "' has " +
                                  std::to_string(at[n].size()) +
                                  " cables: every end cap needs four to carry two");
    }
  }
  return at;
}

}  // namespace

// Hierholzer's walk from the lowest node with an unused cable, always taking the
// lowest-numbered unused cable: every trail it walks is closed, so each node leaves by as many
// cables as it enters by (two of its four), and the node a cable is left from carries it.
std::vector<std::array<int, 2>> carried_cables(const model::TensegrityModel& model) {
  const std::vector<std::vector<int>> at = incident_muscles(model);
  std::vector<bool> used(model.muscles.size(), false);
  std::vector<std::size_t> next(at.size(), 0);  // per node: the first cable not yet looked at
  std::vector<std::vector<int>> carried(at.size());
  for (std::size_t start = 0; start < at.size(); ++start) {
    std::vector<int> stack{static_cast<int>(start)};
    while (!stack.empty()) {
      const int u = stack.back();
      while (next[u] < at[u].size() && used[at[u][next[u]]]) ++next[u];
      if (next[u] == at[u].size()) {
        stack.pop_back();
        continue;
      }
      const int m = at[u][next[u]];
      used[m] = true;
      carried[u].push_back(m);
      const model::MuscleSpec& muscle = model.muscles[m];
      stack.push_back(muscle.node_a == u ? muscle.node_b : muscle.node_a);
    }
  }
  std::vector<std::array<int, 2>> out;
  for (std::vector<int>& cables : carried) {
    std::sort(cables.begin(), cables.end());  // cable 0 is the lower-numbered one
    out.push_back({cables.at(0), cables.at(1)});
  }
  return out;
}

}  // namespace icosa::sim::sensors
