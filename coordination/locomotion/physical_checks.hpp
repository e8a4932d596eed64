#pragma once

#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "sim/model/tensegrity_model.hpp"
#include "sim/world/robot_reading.hpp"
#include "sim/world/terrain.hpp"

// Whether a gait is physical, over every step of an episode (what a learner could exploit if
// the world let it): loaded rod ends sliding, end caps in the ground, rods touching, muscles
// over their motors' limit. Shared by the open-loop and the flop-and-roll analyses.
namespace icosa::coordination::locomotion {

struct PhysicalChecks {
  long loaded_contact_steps = 0;    // rod ends pressed on the ground with >= 1 N, summed
  long slipping_contact_steps = 0;  // ... of them sliding (friction at its dynamic limit)
  double slipping_fraction = 0.0;
  // The same weighted by normal force: the share of the load the ground carried on sliding
  // rod ends.
  double slipping_load_fraction = 0.0;
  // How far loaded rod ends slid along the ground, all together (horizontal displacement
  // from one step to the next while loaded and sliding), beside the distance rolled.
  double slip_distance_m = 0.0;
  long rod_contact_steps = 0;          // steps with two of the robot's rods touching (capsules)
  long shaft_contact_steps = 0;        // steps with a rod's shaft, not only its ends, on the ground
  double deepest_penetration_m = 0.0;  // of an end cap into the ground (radius - height)
  double tension_limit_n = 0.0;        // the motors' limit (4.1)
  double time_over_limit_s = 0.0;      // some muscle above it (its motor back-driven)
};

// The checks as the analyses' summary.json writes them (fractions, steps, metres, newtons).
nlohmann::ordered_json to_json(const PhysicalChecks& checks);

// Accumulates PhysicalChecks from one reading per step.
class PhysicalCheckRecorder {
 public:
  PhysicalCheckRecorder(const sim::model::TensegrityModel& model,
                        const sim::world::Terrain& terrain, double step_s,
                        const sim::world::RobotReading& start);
  void observe(const sim::world::RobotReading& reading);  // after each step
  PhysicalChecks result() const;                          // the fractions filled in

 private:
  const sim::model::TensegrityModel& model_;
  const sim::world::Terrain& terrain_;
  double step_s_;
  PhysicalChecks checks_;
  double load_ = 0.0, slipping_load_ = 0.0;
  std::vector<sim::geometry::Vec3> previous_nodes_;
};

}  // namespace icosa::coordination::locomotion
