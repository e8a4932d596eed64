#pragma once

#include <array>
#include <optional>
#include <vector>

#include "sim/model/tensegrity_model.hpp"

// The symmetries of a tensegrity model, the ground of flop-and-roll's policy pooling
// (dissertation 5.2): a node permutation that maps every rod onto a rod, every muscle onto a
// muscle and keeps every distance between nodes (so it is a rotation or reflection of the
// shape, not only of the graph). The dissertation hand-coded its pooling map; here any
// symmetric model gets its own.
namespace icosa::coordination::locomotion::flop_roll {

struct ModelSymmetry {
  std::vector<int> node_of;    // node n goes to node_of[n]
  std::vector<int> muscle_of;  // muscle m goes to muscle_of[m]
};

// Whether a muscle joins nodes a and b (in either order).
bool joined_by_muscle(const sim::model::TensegrityModel& model, int a, int b);

// Every symmetry of the model, the identity first. Distances are compared to `tolerance_m`.
std::vector<ModelSymmetry> model_symmetries(const sim::model::TensegrityModel& model,
                                            double tolerance_m = 1e-9);

// A flop state (5.2): the face the robot rests on, as nodes (a, b, c), and the side (a, b)
// it is to flop over, which must be a muscle edge.
using FlopState = std::array<int, 3>;

// The canonical flop states the pooled policies are learned for: the first equilateral hull
// face over its first side, and the first isosceles face over a muscle side (its third node
// the one the long open side leaves out of the flop). nullopt for a model without that face.
std::optional<FlopState> canonical_equilateral_state(const sim::model::TensegrityModel& model);
std::optional<FlopState> canonical_isosceles_state(const sim::model::TensegrityModel& model);

// A symmetry that takes `state` onto `canonical`: the side's ends onto the side's ends (in
// either order: a flop over a side has no direction along it) and c onto c; the first found,
// if any (on the icosahedron there is exactly one per face and side). Its muscle_of is the
// pooling map F of 5.2 for that state: the controller of muscle m plays the canonical role
// muscle_of[m].
std::optional<ModelSymmetry> symmetry_onto(const std::vector<ModelSymmetry>& symmetries,
                                           const FlopState& state, const FlopState& canonical);

}  // namespace icosa::coordination::locomotion::flop_roll
