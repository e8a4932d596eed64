#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "sim/world/robot_reading.hpp"

namespace icosa::sim::world {

class World;

// What a controller commands at a control instant: muscles whose bit is set in `mask` take
// targets_m[i] (World::set_targets).
struct MotorCommand {
  std::vector<double> targets_m;
  std::uint32_t mask = 0xFFFFFFu;
};

// A control instant of one robot: its index k (at time k times the control period from the
// episode's start) and the robot's reading, taken from the world only when a controller asks
// for it (an open-loop player never does; a reading is not free).
class ControlInstant {
 public:
  ControlInstant(const World& world, std::size_t robot, long index);

  long index() const { return index_; }
  // The world's time now (free: no reading taken).
  double time_s() const;
  std::size_t robot() const { return robot_; }
  const RobotReading& reading() const;

 private:
  const World& world_;
  std::size_t robot_;
  long index_;
  mutable std::optional<RobotReading> reading_;
};

// A robot's controller in an episode (sim/world/episode.hpp): called at every control
// instant, it commands the robot's motor targets, or nothing (the motors keep theirs).
class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::optional<MotorCommand> control(const ControlInstant& now) = 0;
  // Where the robot is headed, for its outcome's distance toward it (none by default).
  virtual std::optional<geometry::Vec3> goal_m() const { return std::nullopt; }
};

// Fills `targets_m` (one per muscle; it keeps what the last call left in it) and `mask` from
// what the robot senses now.
using ControlFunction = std::function<void(const RobotReading& now, std::vector<double>& targets_m,
                                           std::uint32_t& mask)>;

// A controller made of a ControlFunction, optionally headed for a goal: for tests and tools.
class FunctionController : public Controller {
 public:
  FunctionController(ControlFunction function, std::size_t muscles,
                     std::optional<geometry::Vec3> goal_m = std::nullopt);
  std::optional<MotorCommand> control(const ControlInstant& now) override;
  std::optional<geometry::Vec3> goal_m() const override { return goal_m_; }

 private:
  ControlFunction function_;
  std::vector<double> targets_m_;
  std::optional<geometry::Vec3> goal_m_;
};

}  // namespace icosa::sim::world
