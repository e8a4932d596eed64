#pragma once

#include <functional>
#include <memory>

#include "coordination/locomotion/flop_roll/flop_roll_driver.hpp"
#include "sim/world/controller.hpp"

namespace icosa::sim::world {
class World;
}

namespace icosa::coordination::locomotion::flop_roll {

// Where a headless flop-and-roll player's sensing comes from. Without one it reads the
// world's truth (sensing_of a reading: what learning uses); with one, whatever the senses
// make of the world: a state estimator fed by sensor models (components/sensing), so that a
// trial runs the controller on what a real robot could know.
class FlopRollSenses {
 public:
  virtual ~FlopRollSenses() = default;
  // After every step of the world (steps_done 0: before the first), where sensors sample.
  virtual void observe(const sim::world::World& world, long steps_done) = 0;
  // What the controller senses at a control instant.
  virtual FlopRollSensing sense(const sim::world::ControlInstant& now) = 0;
};

// Makes a trial's senses for its world (robot 0), once the world is built.
using FlopRollSensesFactory =
    std::function<std::shared_ptr<FlopRollSenses>(const sim::world::World& world)>;

}  // namespace icosa::coordination::locomotion::flop_roll
