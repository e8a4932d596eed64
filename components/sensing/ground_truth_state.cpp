#include "components/sensing/ground_truth_state.hpp"

#include "coordination/locomotion/flop_roll/flop_roll_controller.hpp"

namespace icosa::components::sensing {

msg::RobotState state_from_ground_truth(const msg::GroundTruth& truth) {
  msg::RobotState state;
  state.robot_id(truth.robot_id());
  state.stamp(truth.stamp());
  state.body_pose(truth.body_pose());
  state.body_velocity(truth.body_velocity());
  state.base_face(truth.base_face());
  state.base_face_source(3);
  state.rod_end_in_contact(truth.rod_end_in_contact());
  state.leaning(coordination::locomotion::flop_roll::is_leaning(truth.rod_end_on_obstacle(),
                                                                truth.robot_contacts()));
  state.source(1);
  return state;
}

}  // namespace icosa::components::sensing
