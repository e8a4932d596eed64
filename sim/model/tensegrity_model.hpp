#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sim/config/yaml_field.hpp"
#include "sim/geometry/icosahedron.hpp"

namespace icosa::sim::model {

// A rigid strut between two nodes: a tube with an end cap at each node.
struct RodSpec {
  std::string name;
  int node_a = 0;
  int node_b = 1;
  double mass_kg = 3.0;
  double radius_m = 0.025;  // also the radius of the end caps that touch the ground
  // The share of mass_kg in the tube, 0..1; the rest sits in the two end caps,
  // half each. 1: a uniform rod. See rod_inertia() for the mass properties.
  double tube_mass_fraction = 1.0;
};

// A tension-only cable between two nodes: |F| = k (l - r) + c dl/dt, 0 when slack.
struct MuscleSpec {
  std::string name;
  int node_a = 0;
  int node_b = 1;
  double stiffness_n_m = 3000.0;
  double damping_n_s_m = 0.0;
  double rest_length_m = 0.9;  // at the start of an episode
  bool enabled = true;         // a disabled (broken) muscle exerts no force
};

// The motor of every muscle: slews the rest length toward its target at
// speed_m_s; above tension_limit_n it is back-driven and lets cable out.
struct MotorSpec {
  double speed_m_s = 0.3;
  double tension_limit_n = 300.0;
  double min_rest_length_m = 0.5;
  double max_rest_length_m = 1.1;  // fully let out
};

// Contact of the rods (capsules: the axis swept by the rod's radius) with the
// terrain, obstacles, each other and other robots' rods: a compliant normal
// force with Hunt-Crossley dissipation; against the terrain also stick-slip
// Coulomb friction (sim/world/stick_slip_friction.hpp): an anchor
// spring-damper per contact that holds until mu_s Fn, then slides at mu_d Fn.
struct ContactSpec {
  double stiffness_n_m = 1e5;
  double dissipation_s_m = 1.0;
  double static_friction = 1.0;
  double dynamic_friction = 0.8;
  double friction_stiffness_n_m = 1e5;    // tangential anchor spring
  double friction_damping_n_s_m = 600.0;  // tangential anchor damper
  // Where terrain friction acts: on the rod's axis (default: a rod's spin about its own axis
  // is left free, so an end cap cannot roll on it), or at the contact point on the capsule's
  // surface, as Bullet's contacts in NTRT do (rods may roll; docs/sim.md, "Friction").
  enum class FrictionAt { axis, surface };
  FrictionAt friction_at = FrictionAt::axis;
};

// A face of the convex hull of the nodes, and how many of its edges are muscles
// (3: an equilateral face; 2: an isosceles one, whose third edge joins two rod ends).
struct HullFace {
  std::array<int, 3> nodes{};
  int muscle_edges = 0;
};

// A tensegrity robot as loaded from config/robots/*.yaml: the fixed model,
// apart from any simulation state.
struct TensegrityModel {
  std::string name;
  std::string source_file;
  std::string topology;               // "icosahedron" enables the icosahedron checks
  std::vector<geometry::Vec3> nodes;  // model-frame positions [m], origin at the centre
  std::vector<RodSpec> rods;
  std::vector<MuscleSpec> muscles;
  MotorSpec motor;
  ContactSpec contact;
  std::vector<HullFace> hull_faces;  // filled by the loader
  // Where each value came from, so validate() can point at the line to fix.
  // Keys are model paths: "nodes", "nodes[3]", "rods[2]", "rods[2].mass_kg",
  // "muscles[5]", "muscles[5].nodes", "motor.speed_m_s", ... A value taken
  // from muscle_defaults (or an override) maps to that field's location.
  // Models built in code may leave it empty: errors then name the file only.
  std::map<std::string, config::ConfigLocation> origins;
};

// Loads and validates a model file. Every problem is one config::ConfigError
// naming the file and the offending entry. The format, every key optional
// unless marked (unknown keys are errors):
//   name: superball                         (required)
//   topology: icosahedron | generic         (default generic; icosahedron adds
//                                            the 12-node/6-rod/24-muscle checks)
//   nodes: [[x, y, z], ...]                 (required) model frame, metres
//   rod_defaults: {mass_kg, radius_m, tube_mass_fraction}
//   rods: [{name, nodes: [a, b], mass_kg, radius_m,
//           tube_mass_fraction}, ...]                               (required)
//   muscle_defaults: {stiffness_n_m, damping_n_s_m, rest_length_m}
//   muscles: [{name, nodes: [a, b], stiffness_n_m, damping_n_s_m,
//              rest_length_m, enabled}, ...]                        (required)
//   motor: {speed_m_s, tension_limit_n, min_rest_length_m, max_rest_length_m}
//   contact: {stiffness_n_m, dissipation_s_m, static_friction,
//             dynamic_friction, friction_stiffness_n_m, friction_damping_n_s_m}
// Node indices are zero-based; names default to "rod<i>" / "m<i>". Per-entry
// keys override the *_defaults, which override the struct defaults above.
TensegrityModel load_model(const std::filesystem::path& file);
// The same from YAML text; `file_label` stands for the file in messages.
TensegrityModel load_model_from_string(const std::string& text, const std::string& file_label);
// A preset by name ("superball", "superball-openloop") from the robots
// directory: config::config_directory()/robots ($ICOSA_CONFIG_DIR/robots when set, else the
// install prefix's share/icosa/config/robots; in the build tree, the source tree's presets).
TensegrityModel load_model_preset(const std::string& name);
std::filesystem::path robots_directory();
// Changes a loaded model from a mapping (an experiment's or world's
// `model_overrides:`), then validates again. Keys, each optional:
//   motor: {...}, contact: {...}   any of the model file's keys, replaced
//   muscles: {stiffness_n_m, damping_n_s_m, rest_length_m}   set on every muscle
//   rods: {mass_kg, radius_m, tube_mass_fraction}              set on every rod
//   rest_lengths_m: [r0, r1, ...]  one per muscle (not with muscles.rest_length_m)
//   disabled_muscles: [3, 7]       zero-based indices; those muscles break
// Unknown keys are errors. On any error `model` is left unchanged.
void apply_overrides(TensegrityModel& model, const config::YamlField& overrides);
// The checks load_model makes; throws config::ConfigError. Besides values in
// range and node references that exist: every node is the end of exactly one
// rod (the world hangs each node on one rod body), no muscle duplicates another
// or a rod, and start rest lengths lie within the motor's min..max.
void validate(const TensegrityModel& model);
// The faces of the convex hull of the model's nodes, each in outward
// (right-hand) order starting at its lowest node, sorted; muscle_edges counts
// every muscle, enabled or not. Assumes no four hull nodes are coplanar.
std::vector<HullFace> compute_hull_faces(const TensegrityModel& model);

}  // namespace icosa::sim::model
