#pragma once

#include <cstddef>

#include "sim/model/tensegrity_model.hpp"
#include "sim/world/robot_runtime.hpp"

// Internal to sim/world. Kept C++17-clean: the Simbody files include it.
namespace icosa::sim::world {

// One step of a robot's motors (dt: the step): each rest length slews toward
// its target at the motor speed (times `speed_factor` and the muscle's
// noise: a speed anywhere in z (1 +- x/100), above 100% it may run the wrong
// way), or gives cable when its tension is over the limit (back-driven by
// the cable: no noise). Uses the tensions of the step's force evaluation.
void update_motors(RobotRuntime& runtime, const model::MotorSpec& motor, double speed_factor,
                   double dt);

// Actuation noise x% (5.3.5): the motor's speed is z (1 + u x/100), u uniform
// in [-1, 1] from the robot's generator, drawn once per control period (each
// command) and held.
void draw_motor_noise(RobotState& robot, std::size_t muscle, double noise_percent);

}  // namespace icosa::sim::world
