#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include "sim/model/model_origins.hpp"
#include "sim/model/node_pair.hpp"
#include "sim/model/tensegrity_model.hpp"

namespace icosa::sim::model {
namespace {

using detail::describe_muscle;
using detail::describe_rod;
using detail::fail_at;

std::string number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string index_key(const std::string& list, std::size_t index) {
  return list + "[" + std::to_string(index) + "]";
}

void require_positive(const TensegrityModel& model, const std::string& key, const std::string& who,
                      double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    const std::string field = key.substr(key.find_last_of('.') + 1);
    detail::fail_at(model, key, who + field + " must be positive, got " + number(value));
  }
}

void require_non_negative(const TensegrityModel& model, const std::string& key,
                          const std::string& who, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    const std::string field = key.substr(key.find_last_of('.') + 1);
    detail::fail_at(model, key, who + field + " must be zero or positive, got " + number(value));
  }
}

void require_fraction(const TensegrityModel& model, const std::string& key, const std::string& who,
                      double value) {
  if (!(value >= 0.0 && value <= 1.0)) {
    const std::string field = key.substr(key.find_last_of('.') + 1);
    detail::fail_at(model, key, who + field + " must lie in [0, 1], got " + number(value));
  }
}

// The node indices of a rod or muscle exist and differ.
void check_node_pair(const TensegrityModel& model, const std::string& key, const std::string& who,
                     int a, int b) {
  const int count = static_cast<int>(model.nodes.size());
  for (const int node : {a, b}) {
    if (node < 0 || node >= count) {
      detail::fail_at(model, key + ".nodes",
                      who + ": node " + std::to_string(node) + " does not exist (nodes are 0.." +
                          std::to_string(count - 1) + ")");
    }
  }
  if (a == b)
    detail::fail_at(model, key + ".nodes",
                    who + ": joins node " + std::to_string(a) + " to itself");
}

// What every rod and muscle (`member`, the index-th of its list) is checked for first: its
// nodes (check_node_pair), and a name no earlier one of its list has (`names` holds theirs;
// `describe` names the one that has it).
template <class Member>
void check_nodes_and_name(const TensegrityModel& model, const std::string& key,
                          const std::string& who, const Member& member, std::size_t index,
                          std::map<std::string, std::size_t>& names,
                          std::string (*describe)(const TensegrityModel&, std::size_t)) {
  check_node_pair(model, key, who, member.node_a, member.node_b);
  if (const auto [it, fresh] = names.emplace(member.name, index); !fresh) {
    detail::fail_at(
        model, key,
        who + ": name '" + member.name + "' is already used by " + describe(model, it->second));
  }
}

void check_nodes(const TensegrityModel& model) {
  if (model.name.empty()) detail::fail_at(model, "name", "the model needs a name");
  if (model.topology != "" && model.topology != "generic" && model.topology != "icosahedron") {
    detail::fail_at(model, "topology",
                    "unknown topology '" + model.topology + "' (expected icosahedron or generic)");
  }
  if (model.nodes.size() < 2) {
    detail::fail_at(model, "nodes",
                    "a model needs at least two nodes, got " + std::to_string(model.nodes.size()));
  }
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const geometry::Vec3& p = model.nodes[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      detail::fail_at(model, index_key("nodes", i),
                      "node " + std::to_string(i) + " is not a finite position");
    }
  }
}

void check_rods(const TensegrityModel& model) {
  if (model.rods.empty()) detail::fail_at(model, "rods", "a model needs at least one rod");
  std::map<std::pair<int, int>, std::size_t> pairs;
  std::map<std::string, std::size_t> names;
  std::vector<int> owner(model.nodes.size(), -1);
  for (std::size_t i = 0; i < model.rods.size(); ++i) {
    const RodSpec& rod = model.rods[i];
    const std::string key = index_key("rods", i);
    const std::string who = detail::describe_rod(model, i);
    check_nodes_and_name(model, key, who, rod, i, names, detail::describe_rod);
    if (const auto [it, fresh] = pairs.emplace(node_pair(rod.node_a, rod.node_b), i); !fresh) {
      detail::fail_at(model, key + ".nodes",
                      who + ": joins the same nodes as " + detail::describe_rod(model, it->second));
    }
    if (distance(model.nodes[rod.node_a], model.nodes[rod.node_b]) <= 1e-9) {
      detail::fail_at(model, key + ".nodes",
                      who + ": nodes " + std::to_string(rod.node_a) + " and " +
                          std::to_string(rod.node_b) + " are at the same position (zero length)");
    }
    require_positive(model, key + ".mass_kg", who + ": ", rod.mass_kg);
    require_positive(model, key + ".radius_m", who + ": ", rod.radius_m);
    require_fraction(model, key + ".tube_mass_fraction", who + ": ", rod.tube_mass_fraction);
    // The world attaches every node to exactly one rod body (a class-1 tensegrity).
    for (const int node : {rod.node_a, rod.node_b}) {
      if (owner[node] >= 0) {
        detail::fail_at(model, key + ".nodes",
                        who + ": node " + std::to_string(node) + " is already the end of " +
                            detail::describe_rod(model, static_cast<std::size_t>(owner[node])) +
                            " (every node must be the end of exactly one rod)");
      }
      owner[node] = static_cast<int>(i);
    }
  }
  for (std::size_t node = 0; node < owner.size(); ++node) {
    if (owner[node] < 0) {
      detail::fail_at(model, index_key("nodes", node),
                      "node " + std::to_string(node) +
                          " is the end of no rod (every node must be the end of exactly one rod)");
    }
  }
}

void check_motor(const TensegrityModel& model) {
  const MotorSpec& motor = model.motor;
  require_positive(model, "motor.speed_m_s", "motor: ", motor.speed_m_s);
  require_positive(model, "motor.tension_limit_n", "motor: ", motor.tension_limit_n);
  require_positive(model, "motor.min_rest_length_m", "motor: ", motor.min_rest_length_m);
  require_positive(model, "motor.max_rest_length_m", "motor: ", motor.max_rest_length_m);
  if (motor.min_rest_length_m >= motor.max_rest_length_m) {
    detail::fail_at(model, "motor.min_rest_length_m",
                    "motor: min_rest_length_m (" + number(motor.min_rest_length_m) +
                        ") must be less than max_rest_length_m (" +
                        number(motor.max_rest_length_m) + ")");
  }
}

void check_contact(const TensegrityModel& model) {
  const ContactSpec& contact = model.contact;
  require_positive(model, "contact.stiffness_n_m", "contact: ", contact.stiffness_n_m);
  require_non_negative(model, "contact.dissipation_s_m", "contact: ", contact.dissipation_s_m);
  require_non_negative(model, "contact.static_friction", "contact: ", contact.static_friction);
  require_non_negative(model, "contact.dynamic_friction", "contact: ", contact.dynamic_friction);
  if (contact.dynamic_friction > contact.static_friction) {
    detail::fail_at(model, "contact.dynamic_friction",
                    "contact: dynamic_friction (" + number(contact.dynamic_friction) +
                        ") must not exceed static_friction (" + number(contact.static_friction) +
                        ")");
  }
  require_positive(model, "contact.friction_stiffness_n_m",
                   "contact: ", contact.friction_stiffness_n_m);
  require_non_negative(model, "contact.friction_damping_n_s_m",
                       "contact: ", contact.friction_damping_n_s_m);
}

void check_muscles(const TensegrityModel& model) {
  std::map<std::pair<int, int>, std::size_t> pairs;
  std::map<std::pair<int, int>, std::size_t> rods;
  for (std::size_t r = 0; r < model.rods.size(); ++r) {
    rods.emplace(node_pair(model.rods[r].node_a, model.rods[r].node_b), r);
  }
  std::map<std::string, std::size_t> names;
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    const MuscleSpec& muscle = model.muscles[i];
    const std::string key = index_key("muscles", i);
    const std::string who = detail::describe_muscle(model, i);
    check_nodes_and_name(model, key, who, muscle, i, names, detail::describe_muscle);
    const auto nodes = node_pair(muscle.node_a, muscle.node_b);
    if (const auto [it, fresh] = pairs.emplace(nodes, i); !fresh) {
      detail::fail_at(model, key + ".nodes",
                      who + ": joins nodes " + std::to_string(nodes.first) + " and " +
                          std::to_string(nodes.second) + ", as " +
                          detail::describe_muscle(model, it->second) + " already does");
    }
    if (const auto rod = rods.find(nodes); rod != rods.end()) {
      detail::fail_at(model, key + ".nodes",
                      who + ": joins the two ends of " + detail::describe_rod(model, rod->second));
    }
    require_positive(model, key + ".stiffness_n_m", who + ": ", muscle.stiffness_n_m);
    require_non_negative(model, key + ".damping_n_s_m", who + ": ", muscle.damping_n_s_m);
    require_positive(model, key + ".rest_length_m", who + ": ", muscle.rest_length_m);
    if (muscle.rest_length_m < model.motor.min_rest_length_m ||
        muscle.rest_length_m > model.motor.max_rest_length_m) {
      detail::fail_at(model, key + ".rest_length_m",
                      who + ": rest_length_m " + number(muscle.rest_length_m) +
                          " is outside the motor's range " + number(model.motor.min_rest_length_m) +
                          ".." + number(model.motor.max_rest_length_m) + " m");
    }
  }
}

// The 6-strut icosahedron (SUPERball): the shape every later part relies on
// (base triangles, flop-and-roll policy pooling).
void check_icosahedron(const TensegrityModel& model) {
  const std::string shape = "topology icosahedron needs exactly ";
  if (model.nodes.size() != 12) {
    detail::fail_at(model, "nodes", shape + "12 nodes, got " + std::to_string(model.nodes.size()));
  }
  if (model.rods.size() != 6) {
    detail::fail_at(model, "rods", shape + "6 rods, got " + std::to_string(model.rods.size()));
  }
  if (model.muscles.size() != 24) {
    detail::fail_at(model, "muscles",
                    shape + "24 muscles, got " + std::to_string(model.muscles.size()));
  }
  std::vector<std::vector<std::size_t>> on_node(model.nodes.size());
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    on_node[model.muscles[i].node_a].push_back(i);
    on_node[model.muscles[i].node_b].push_back(i);
  }
  for (std::size_t node = 0; node < on_node.size(); ++node) {
    if (on_node[node].size() != 4) {
      std::string listing;
      for (const auto i : on_node[node]) {
        listing += (listing.empty() ? "" : ", ") + detail::describe_muscle(model, i);
      }
      detail::fail_at(model, index_key("nodes", node),
                      "node " + std::to_string(node) + " is on " +
                          std::to_string(on_node[node].size()) + " muscles (" +
                          (listing.empty() ? "none" : listing) +
                          "); an icosahedron has 4 on every node");
    }
  }
  const auto faces = compute_hull_faces(model);
  if (faces.size() != 20) {
    detail::fail_at(model, "nodes",
                    "the convex hull of the nodes has " + std::to_string(faces.size()) +
                        " triangular faces; an icosahedron has 20 (check the positions)");
  }
  int equilateral = 0;
  int isosceles = 0;
  const HullFace* odd = nullptr;
  for (const auto& face : faces) {
    if (face.muscle_edges == 3) {
      ++equilateral;
    } else if (face.muscle_edges == 2) {
      ++isosceles;
    } else if (odd == nullptr) {
      odd = &face;
    }
  }
  if (equilateral != 8 || isosceles != 12) {
    std::string problem = "of the 20 hull faces " + std::to_string(equilateral) +
                          " have 3 muscle edges and " + std::to_string(isosceles) +
                          " have 2; an icosahedron tensegrity has 8 and 12";
    if (odd != nullptr) {
      problem += " (face " + std::to_string(odd->nodes[0]) + "-" + std::to_string(odd->nodes[1]) +
                 "-" + std::to_string(odd->nodes[2]) + " has " + std::to_string(odd->muscle_edges) +
                 ")";
    }
    detail::fail_at(model, "muscles", problem);
  }
}

}  // namespace

void validate(const TensegrityModel& model) {
  check_nodes(model);
  check_rods(model);
  check_motor(model);
  check_contact(model);
  check_muscles(model);
  if (model.topology == "icosahedron") check_icosahedron(model);
}

}  // namespace icosa::sim::model
