#pragma once

#include <array>
#include <map>
#include <vector>

#include "components/finite_sample.hpp"
#include "components/runtime/component.hpp"
#include "sim/geometry/icosahedron.hpp"

namespace icosa::components::demo {

// A kinematic stand-in for robots, for demos and tools while no physics world
// runs: each robot's rigid icosahedron glides on a circle and its motors slew
// rest lengths toward the commanded targets at the motor speed. Lengths are
// the rigid shape's, tensions k * max(0, length - rest). It is NOT a physics
// simulation (the Simbody world is).
//
// Parameters: robot_ids [0], rate_hz 20, circle_radius_m 2, speed_m_s 0.2,
// motor_speed_m_s 0.2, stiffness_n_m 3000, initial_rest_length_m 0.85.
// Publishes ground_truth (the kinematic truth: a state_estimator with source ground_truth turns
// it into robot_state), muscle_state; subscribes muscle_command.
class DemoRobot final : public runtime::Component {
 public:
  using Component::Component;

 private:
  struct Robot {
    std::uint32_t id;
    std::array<double, 24> rest_lengths_m;
    std::array<double, 24> targets_m;
  };

  void on_configure(runtime::Parameters& params) override;
  void on_command(const msg::MuscleCommand& command);
  void step();
  void publish_robot(const Robot& robot, double t);

  sim::geometry::IcosahedronGeometry shape_ = sim::geometry::make_icosahedron();
  std::vector<Robot> robots_;
  std::map<std::uint32_t, std::size_t> index_of_;
  double rate_hz_ = 20.0;
  double radius_m_ = 2.0;
  double speed_m_s_ = 0.2;
  double motor_speed_m_s_ = 0.2;
  double stiffness_n_m_ = 3000.0;
  double start_s_ = 0.0;
  bool started_ = false;
  runtime::Publisher<msg::GroundTruth> state_out_;
  runtime::Publisher<msg::MuscleState> muscles_out_;
  DroppedSamples dropped_commands_;  // non-finite muscle_commands, warned once per robot
};

}  // namespace icosa::components::demo
