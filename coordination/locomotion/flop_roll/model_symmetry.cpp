#include "coordination/locomotion/flop_roll/model_symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <utility>

namespace icosa::coordination::locomotion::flop_roll {
namespace {

// Element kind between two nodes: 0 none, 1 rod, 2 muscle; and the muscle's index.
struct Graph {
  std::vector<std::vector<int>> kind;
  std::map<std::pair<int, int>, int> muscle_index;
};

Graph graph_of(const sim::model::TensegrityModel& model) {
  const std::size_t n = model.nodes.size();
  Graph g{std::vector<std::vector<int>>(n, std::vector<int>(n, 0)), {}};
  for (const auto& rod : model.rods)
    g.kind[rod.node_a][rod.node_b] = g.kind[rod.node_b][rod.node_a] = 1;
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    const auto& muscle = model.muscles[m];
    g.kind[muscle.node_a][muscle.node_b] = g.kind[muscle.node_b][muscle.node_a] = 2;
    g.muscle_index[{std::min(muscle.node_a, muscle.node_b),
                    std::max(muscle.node_a, muscle.node_b)}] = static_cast<int>(m);
  }
  return g;
}

std::optional<FlopState> state_on(const sim::model::TensegrityModel& model, int muscle_edges) {
  const Graph g = graph_of(model);
  for (const auto& face : model.hull_faces) {
    if (face.muscle_edges != muscle_edges) continue;
    const auto& v = face.nodes;
    // The side to flop over is a muscle edge; on an isosceles face, the one whose third node
    // ends the other muscle edge (so the open side is never flopped over).
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
      if (g.kind[a][b] == 2 && (muscle_edges == 3 || g.kind[b][c] == 2)) return FlopState{a, b, c};
    }
  }
  return std::nullopt;
}

}  // namespace

bool joined_by_muscle(const sim::model::TensegrityModel& model, int a, int b) {
  return std::any_of(model.muscles.begin(), model.muscles.end(),
                     [&](const sim::model::MuscleSpec& m) {
                       return (m.node_a == a && m.node_b == b) || (m.node_a == b && m.node_b == a);
                     });
}

std::vector<ModelSymmetry> model_symmetries(const sim::model::TensegrityModel& model,
                                            double tolerance_m) {
  const int n = static_cast<int>(model.nodes.size());
  const Graph g = graph_of(model);
  std::vector<ModelSymmetry> out;
  std::vector<int> image(n, -1);
  std::vector<bool> used(n, false);
  // Backtracking: node i's image must keep its element and its distance to every node placed.
  const std::function<void(int)> place = [&](int i) {
    if (i == n) {
      ModelSymmetry s{image, std::vector<int>(model.muscles.size())};
      for (std::size_t m = 0; m < model.muscles.size(); ++m) {
        const int a = image[model.muscles[m].node_a], b = image[model.muscles[m].node_b];
        s.muscle_of[m] = g.muscle_index.at({std::min(a, b), std::max(a, b)});
      }
      out.push_back(std::move(s));
      return;
    }
    for (int j = 0; j < n; ++j) {
      if (used[j]) continue;
      bool fits = true;
      for (int k = 0; k < i && fits; ++k) {
        fits =
            g.kind[i][k] == g.kind[j][image[k]] &&
            std::abs(sim::geometry::distance(model.nodes[i], model.nodes[k]) -
                     sim::geometry::distance(model.nodes[j], model.nodes[image[k]])) <= tolerance_m;
      }
      if (!fits) continue;
      image[i] = j;
      used[j] = true;
      place(i + 1);
      used[j] = false;
      image[i] = -1;
    }
  };
  place(0);
  // Images are tried in index order, so the identity is the first symmetry found.
  return out;
}

std::optional<FlopState> canonical_equilateral_state(const sim::model::TensegrityModel& model) {
  return state_on(model, 3);
}

std::optional<FlopState> canonical_isosceles_state(const sim::model::TensegrityModel& model) {
  return state_on(model, 2);
}

std::optional<ModelSymmetry> symmetry_onto(const std::vector<ModelSymmetry>& symmetries,
                                           const FlopState& state, const FlopState& canonical) {
  for (const ModelSymmetry& s : symmetries) {
    const int a = s.node_of[state[0]], b = s.node_of[state[1]];
    if (s.node_of[state[2]] == canonical[2] &&
        ((a == canonical[0] && b == canonical[1]) || (a == canonical[1] && b == canonical[0]))) {
      return s;
    }
  }
  return std::nullopt;
}

}  // namespace icosa::coordination::locomotion::flop_roll
