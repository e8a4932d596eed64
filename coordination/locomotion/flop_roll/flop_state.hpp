#pragma once

#include <array>
#include <optional>
#include <vector>

#include "coordination/locomotion/flop_roll/model_symmetry.hpp"
#include "sim/model/tensegrity_model.hpp"

// Flop and roll's state (dissertation 5.2) from what a real robot has: the contact flags of
// its rod ends and the goal's direction in its own (model) frame. The same code runs on the
// simulator's robot_state and on hardware.
namespace icosa::coordination::locomotion::flop_roll {

// The hull face the robot rests on: the face whose three nodes are exactly the rod ends in
// contact; -1 otherwise (fewer or more contacts, or three that are not a face: mid-flop).
int base_face_from_contacts(const sim::model::TensegrityModel& model,
                            const std::vector<bool>& contact);
// The same, and with more than three contacts (for a robot that leans: a rod end also touching
// an obstacle or another robot; FlopRollSensing::leaning) the face, of those whose three nodes all
// touch, that faces the ground: its outward normal, turned by the body orientation (w, x, y, z),
// within 25 degrees of straight down. Without it a robot leaning on an obstacle would never act
// again.
int base_face_from_contacts(const sim::model::TensegrityModel& model,
                            const std::vector<bool>& contact,
                            const std::array<double, 4>& orientation);

// The outward unit normal of hull face `face`, model frame (the model's centre inside the hull).
sim::geometry::Vec3 hull_face_normal(const sim::model::TensegrityModel& model, int face);

// The flop state on hull face `face` toward `goal_direction` (model frame; only its part in
// the face's plane counts): the side of the face, among those a flop may go over (the three
// sides of an equilateral face, the two muscle sides of an isosceles one: never the open
// side, 5.2), whose outward direction is nearest the goal's. The state's third node is the
// face's node off that side.
FlopState flop_state_toward(const sim::model::TensegrityModel& model, int face,
                            const sim::geometry::Vec3& goal_direction);

}  // namespace icosa::coordination::locomotion::flop_roll
