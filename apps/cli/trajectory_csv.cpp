#include "apps/cli/trajectory_csv.hpp"

#include <fmt/core.h>

#include <cmath>

namespace icosa::apps::cli {
namespace {

// The header of nodes.csv: time_s, then r{r}_n{n}_x, _y, _z, _contact for
// every robot r and every node (rod end) n of its model.
std::string nodes_header(const sim::world::World& world) {
  std::string header = "time_s";
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    for (std::size_t n = 0; n < world.spec().robots[r].model.nodes.size(); ++n) {
      header += fmt::format(",r{0}_n{1}_x,r{0}_n{1}_y,r{0}_n{1}_z,r{0}_n{1}_contact", r, n);
    }
  }
  return header + "\n";
}

std::string trajectory_row(const sim::world::RobotReading& s, std::size_t r) {
  int contacts = 0;
  for (const bool c : s.node_in_contact) contacts += c ? 1 : 0;
  return fmt::format("{:.4f},{},{:.6f},{:.6f},{:.6f},{:.6f},{},{},{:.6f},{:.6f},{:.6f}\n", s.time_s,
                     r, s.centre_of_mass_m.x, s.centre_of_mass_m.y, s.centre_of_mass_m.z,
                     std::hypot(s.velocity_m_s.x, s.velocity_m_s.y, s.velocity_m_s.z), contacts,
                     s.base_face, s.kinetic_energy_j, s.elastic_energy_j, s.gravity_energy_j);
}

std::string node_columns(const sim::world::RobotReading& s) {
  std::string columns;
  for (std::size_t n = 0; n < s.nodes_m.size(); ++n) {
    columns += fmt::format(",{:.6f},{:.6f},{:.6f},{}", s.nodes_m[n].x, s.nodes_m[n].y,
                           s.nodes_m[n].z, s.node_in_contact[n] ? 1 : 0);
  }
  return columns;
}

}  // namespace

TrajectoryCsv::TrajectoryCsv(const sim::world::World& world, bool nodes) : nodes_(nodes) {
  trajectory_ << "time_s,robot,com_x_m,com_y_m,com_z_m,speed_m_s,contacts,base_face,kinetic_j,"
                 "elastic_j,gravity_j\n";
  if (nodes_) nodes_csv_ << nodes_header(world);
}

void TrajectoryCsv::record(const sim::world::World& world) {
  if (nodes_) nodes_csv_ << fmt::format("{:.4f}", world.time_s());
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    const sim::world::RobotReading s = world.read(r);
    if (nodes_) nodes_csv_ << node_columns(s);
    trajectory_ << trajectory_row(s, r);
  }
  if (nodes_) nodes_csv_ << "\n";
}

}  // namespace icosa::apps::cli
