#include "components/locomotion/muscle_command_sample.hpp"

#include <algorithm>

#include "components/runtime/message_time.hpp"

namespace icosa::components::locomotion {

msg::MuscleCommand muscle_command_sample(std::uint32_t robot_id, runtime::Timestamp stamp,
                                         const std::vector<double>& targets, std::uint32_t mask,
                                         const std::string& model) {
  msg::MuscleCommand out;
  out.robot_id(robot_id);
  out.stamp(runtime::to_message_time(stamp));
  const std::size_t count = std::min(targets.size(), out.target_rest_lengths_m().size());
  for (std::size_t m = 0; m < count; ++m) out.target_rest_lengths_m()[m] = targets[m];
  out.active_mask(mask);
  out.model(model);
  return out;
}

}  // namespace icosa::components::locomotion
