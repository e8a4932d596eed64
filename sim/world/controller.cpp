#include "sim/world/controller.hpp"

#include "sim/world/world.hpp"

namespace icosa::sim::world {

ControlInstant::ControlInstant(const World& world, std::size_t robot, long index)
    : world_(world), robot_(robot), index_(index) {}

double ControlInstant::time_s() const { return world_.time_s(); }

const RobotReading& ControlInstant::reading() const {
  if (!reading_) reading_ = world_.read(robot_);
  return *reading_;
}

FunctionController::FunctionController(ControlFunction function, std::size_t muscles,
                                       std::optional<geometry::Vec3> goal_m)
    : function_(std::move(function)), targets_m_(muscles, 0.0), goal_m_(goal_m) {}

std::optional<MotorCommand> FunctionController::control(const ControlInstant& now) {
  std::uint32_t mask = 0;
  function_(now.reading(), targets_m_, mask);
  return MotorCommand{targets_m_, mask};
}

}  // namespace icosa::sim::world
