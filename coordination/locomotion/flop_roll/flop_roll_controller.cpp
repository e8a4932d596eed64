#include "coordination/locomotion/flop_roll/flop_roll_controller.hpp"

#include <stdexcept>

#include "sim/geometry/vec3_math.hpp"

namespace icosa::coordination::locomotion::flop_roll {

sim::geometry::Vec3 goal_direction_in_model(const std::array<double, 4>& orientation,
                                            const sim::geometry::Vec3& position_m,
                                            const sim::geometry::Vec3& goal_m) {
  const sim::geometry::Vec3 toward{goal_m.x - position_m.x, goal_m.y - position_m.y, 0.0};
  return sim::geometry::unrotate(orientation, toward);
}

FlopRollController::FlopRollController(std::shared_ptr<const PooledFlopPolicy> policy)
    : policy_(std::move(policy)) {
  if (!policy_) throw std::invalid_argument("flop-and-roll controller: no policy");
}

int FlopRollController::base_face(const FlopRollSensing& now) const {
  const sim::model::TensegrityModel& model = policy_->model();
  // Leaning, the face is found from the orientation; on open ground from the contacts alone
  // (the orientation fallback there picked a face mid-flop and cut the gait by a third).
  return now.leaning ? base_face_from_contacts(model, now.node_in_contact, now.orientation)
                     : base_face_from_contacts(model, now.node_in_contact);
}

std::optional<std::vector<double>> FlopRollController::update(const FlopRollSensing& now,
                                                              const sim::geometry::Vec3& goal_m) {
  const sim::model::TensegrityModel& model = policy_->model();
  const int face = base_face(now);
  const bool goal_moved = !goal_ || goal_->x != goal_m.x || goal_->y != goal_m.y;
  if (face >= 0 && (face != face_ || goal_moved)) {
    const FlopState next = flop_state_toward(
        model, face, goal_direction_in_model(now.orientation, now.position_m, goal_m));
    if (face != face_) ++faces_entered_;
    face_ = face;
    goal_ = goal_m;
    if (!state_ || *state_ != next) {
      state_ = next;
      targets_ = policy_->targets(next);
    }
  }
  if (!state_) return std::nullopt;
  return targets_;
}

}  // namespace icosa::coordination::locomotion::flop_roll
