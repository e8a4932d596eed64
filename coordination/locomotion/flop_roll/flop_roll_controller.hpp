#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "coordination/locomotion/flop_roll/pooled_flop_policy.hpp"

// One robot's flop-and-roll controller (dissertation 5.2-5.3): at every control instant it
// takes what a real robot publishes (the contact flags of its rod ends, its orientation and
// position) and the goal, and says the 24 preferred rest lengths. The state is chosen when
// the robot lands on a face, or when the goal moves: mid-flop (not exactly three contacts
// forming a face) and while it rests on the same face toward the same goal the last state
// holds, so a robot that is deforming does not change its mind as its frame tilts (5.1: "the
// algorithm considers itself at the same state and works on completing the flop").
namespace icosa::coordination::locomotion::flop_roll {

struct FlopRollSensing {
  std::vector<bool> node_in_contact;                      // one per rod end
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};  // model frame to world (w, x, y, z)
  sim::geometry::Vec3 position_m;                         // centre of mass, world frame
  // A rod end on an obstacle, or a rod against another robot's. Only then do more than three
  // contacts mean "resting on a face and leaning": on open ground they mean mid-flop.
  bool leaning = false;
  // The motors' rest lengths now (their encoders), one per muscle; empty when unknown. A
  // robot that stops holds them.
  std::vector<double> rest_lengths_m;
};

// Whether a robot leans (FlopRollSensing::leaning), from its rod ends' obstacle flags (any
// range of bools: a reading's vector or robot_state's array) and its rod pairs touching
// another robot: the one rule for headless play and for robot_state over DDS.
template <class Flags>
bool is_leaning(const Flags& rod_end_on_obstacle, int robot_contacts) {
  if (robot_contacts > 0) return true;
  for (const bool on_obstacle : rod_end_on_obstacle) {
    if (on_obstacle) return true;
  }
  return false;
}

class FlopRollController {
 public:
  explicit FlopRollController(std::shared_ptr<const PooledFlopPolicy> policy);

  // The targets for this instant; nullopt before the robot has first rested on a face (it
  // keeps what it had).
  std::optional<std::vector<double>> update(const FlopRollSensing& now,
                                            const sim::geometry::Vec3& goal_m);
  // The face the robot rests on now, by the rule update() uses; -1 mid-flop.
  int base_face(const FlopRollSensing& now) const;

  const std::optional<FlopState>& state() const { return state_; }
  int face() const { return face_; }
  // How many times the state changed face (flops, counting the first landing).
  std::size_t faces_entered() const { return faces_entered_; }

 private:
  std::shared_ptr<const PooledFlopPolicy> policy_;
  std::optional<FlopState> state_;
  std::vector<double> targets_;
  int face_ = -1;
  std::optional<sim::geometry::Vec3> goal_;
  std::size_t faces_entered_ = 0;
};

// The goal's horizontal direction from `position_m`, in the robot's model frame.
sim::geometry::Vec3 goal_direction_in_model(const std::array<double, 4>& orientation,
                                            const sim::geometry::Vec3& position_m,
                                            const sim::geometry::Vec3& goal_m);

}  // namespace icosa::coordination::locomotion::flop_roll
