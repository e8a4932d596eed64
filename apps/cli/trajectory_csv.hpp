#pragma once

#include <sstream>
#include <string>

#include "sim/world/world.hpp"

namespace icosa::apps::cli {

// What `icosa sim` writes as it goes, one row per sample: trajectory.csv (each robot's centre
// of mass, speed, rod ends in contact, base face and energies) and, when asked, nodes.csv
// (every rod end's position and contact flag, columns r<robot>_n<node>_x/_y/_z/_contact).
class TrajectoryCsv {
 public:
  TrajectoryCsv(const sim::world::World& world, bool nodes);

  // One sample of every robot, now.
  void record(const sim::world::World& world);

  bool has_nodes() const { return nodes_; }
  std::string trajectory() const { return trajectory_.str(); }
  std::string nodes() const { return nodes_csv_.str(); }

 private:
  bool nodes_;
  std::ostringstream trajectory_, nodes_csv_;
};

}  // namespace icosa::apps::cli
