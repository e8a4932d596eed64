#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "components/abstract_world/abstract_world_spec.hpp"
#include "components/finite_sample.hpp"
#include "components/runtime/component.hpp"
#include "components/world/world_stepper.hpp"
#include "sim/abstract/abstract_world.hpp"

namespace icosa::components::abstract_world {

// Height of a rolling robot's centre [m]: SUPERball's radius.
inline constexpr double kAbstractRobotRadiusM = 0.75;

// The low-fidelity world on DDS (the dissertation's chapter 6 abstraction of
// rolling locomotion): steps a sim::abstract::AbstractWorld and publishes
// `clock` and `ground_truth` (the topic and type the Simbody world publishes:
// body position at z = 0.75 m, orientation = the heading about z, velocity,
// rod ends zeroed, base_face -1) at their rates in sim time. Each robot
// steers toward the last `goal` addressed to it and stops inside the goal's
// tolerance; a robot without a goal holds still (idle: stop) or rolls on
// straight (idle: roll).
//
// Parameters: those of read_abstract_world_spec, robot_ids (default
// 0..N-1), idle "stop", state_rate_hz 10, clock_rate_hz 10,
// real_time_factor 1 (0: as fast as possible), duration_s 0 (0: no end).
// It keeps pace on the wall clock, so host it with `clock: wall`.
//
// Untrusted input (any program may publish a goal): a goal whose target or tolerance is not
// finite is dropped (the robot keeps its last goal), counted, and reported as a
// component_status warning at the first of each robot.
class AbstractWorldComponent final : public runtime::Component {
 public:
  using Component::Component;
  ~AbstractWorldComponent() override;

  // The world as stepped so far (read from callbacks, or after shutdown).
  const sim::abstract::AbstractWorld* world() const { return world_.get(); }
  // Goals for this world's robots dropped as not finite (any thread).
  long dropped_goals() const { return dropped_goals_.total(); }

 private:
  struct Goal {
    bool set = false;
    double x_m = 0.0, y_m = 0.0, tolerance_m = 0.0;
  };

  void on_configure(runtime::Parameters& params) override;
  void on_activate() override;
  void tick();
  void step_and_publish(long taken);
  void publish_states();
  void on_goal(const msg::Goal& goal);

  std::unique_ptr<sim::abstract::AbstractWorld> world_;
  std::vector<std::uint32_t> robot_ids_;
  std::map<std::uint32_t, std::size_t> index_of_;
  std::vector<Goal> goals_;
  std::vector<double> previous_heading_;
  bool roll_when_idle_ = false;
  world::WorldStepper stepper_;
  DroppedSamples dropped_goals_;
  runtime::Publisher<msg::Clock> clock_out_;
  runtime::Publisher<msg::GroundTruth> state_out_;
};

}  // namespace icosa::components::abstract_world
