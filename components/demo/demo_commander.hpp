#pragma once

#include <cstdint>
#include <vector>

#include "components/runtime/component.hpp"

namespace icosa::components::demo {

// Sends every robot a slow periodic pattern of target rest lengths (each
// muscle phase-shifted), a stand-in for a locomotion controller in demos.
//
// Parameters: robot_ids [0], rate_hz 2, period_s 8, min_rest_length_m 0.7,
// max_rest_length_m 1.1. Publishes muscle_command.
class DemoCommander final : public runtime::Component {
 public:
  using Component::Component;

 private:
  void on_configure(runtime::Parameters& params) override;
  void send();

  std::vector<std::uint32_t> robot_ids_;
  double period_s_ = 8.0;
  double min_m_ = 0.7;
  double max_m_ = 1.1;
  runtime::Publisher<msg::MuscleCommand> out_;
};

}  // namespace icosa::components::demo
