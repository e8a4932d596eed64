#pragma once

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/geometry/vec3_math.hpp"
#include "sim/world/episode.hpp"

namespace icosa::sim::world::testing {

// One measured flop: resting on `face`, pulling `muscle` to the motor's minimum (the
// others at 0.9 m) tips the robot onto `new_face`, moving its centre of mass by `move`
// (model frame). Made by tests/sim/world/tools/make_flop_table.
struct Flop {
  int muscle = 0;
  int new_face = -1;
  geometry::Vec3 move;
};

// face -> its flops: the actions that moved the robot onto another face, or at least
// 20 cm (some end on two rod ends or an edge after the table's 3 s).
inline std::map<int, std::vector<Flop>> load_flop_table(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  std::map<int, std::vector<Flop>> table;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    int face = 0;
    Flop flop;
    fields >> face >> flop.muscle >> flop.new_face >> flop.move.x >> flop.move.y >> flop.move.z;
    const bool moved = std::hypot(flop.move.x, flop.move.y, flop.move.z) > 0.2;
    if ((flop.new_face >= 0 && flop.new_face != face) || moved) table[face].push_back(flop);
  }
  return table;
}

// Rolls toward +x by flops: on each face it pulls the muscle whose measured flop moves the
// centre of mass furthest along +x (the move turned by the robot's orientation now), and
// holds that command until the robot rests on another face (or, when it stays on one
// face for 4 s, lets go and chooses again). A hand-made flop and roll, the
// rolling gait the step-size test needs before a learned one exists.
inline world::ControlFunction flop_roller(const std::map<int, std::vector<Flop>>& table,
                                          double min_rest_m) {
  struct State {
    int face = -2;
    int muscle = -1;
    double since_s = 0.0;
  };
  auto state = std::make_shared<State>();
  return [&table, min_rest_m, state](const world::RobotReading& now, std::vector<double>& targets,
                                     std::uint32_t& mask) {
    mask = 0xFFFFFFu;
    const bool stuck = state->muscle >= 0 && now.time_s - state->since_s > 4.0;
    if (stuck) state->muscle = -1;  // let go for a while, then choose afresh
    if (now.base_face >= 0 && (now.base_face != state->face ||
                               (state->muscle < 0 && now.time_s - state->since_s > 5.0))) {
      state->face = now.base_face;
      state->muscle = -1;
      state->since_s = now.time_s;
      const auto found = table.find(now.base_face);
      double best = -1e9;
      if (found != table.end()) {
        for (const Flop& flop : found->second) {
          const double along = rotate(now.orientation, flop.move).x;
          if (along > best) {
            best = along;
            state->muscle = flop.muscle;
          }
        }
      }
    }
    std::fill(targets.begin(), targets.end(), 0.9);
    if (state->muscle >= 0) targets[static_cast<std::size_t>(state->muscle)] = min_rest_m;
  };
}

}  // namespace icosa::sim::world::testing
