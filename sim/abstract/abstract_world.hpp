#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace icosa::sim::abstract {

// One robot of the rolling world: a point on the field and the direction it
// rolls in (radians from +x toward +y, kept in (-pi, pi]).
struct AbstractRobot {
  double x_m = 0, y_m = 0, heading_rad = 0;
};

struct AbstractWorldSpec {
  double width_m = 50.0, height_m = 50.0;  // the field is [0,width] x [0,height]
  double speed_m_s = 1.0;                  // fixed rolling speed
  // Calibrated to a real gait (empty: speed_m_s in every direction): the speed [m/s] when
  // heading at k * 360 / n degrees (from +x toward +y), k = 0..n-1, interpolated linearly
  // (periodic) in between. Flop and roll, for one, is fast in three directions 120 degrees
  // apart (docs/results.md).
  std::vector<double> speed_by_heading_m_s;
  double max_turn_rad = 0.5;  // most a robot turns in one step
  double step_s = 1.0;
  std::vector<AbstractRobot> robots;
};

// The low-fidelity world of the dissertation's chapter 6 ("the robots roll
// around with a fixed speed, but lower level interactions between the robot
// and the environment are ignored"): the learned flop-and-roll locomotion of
// chapters 4-5 abstracted to a robot that rolls at a fixed speed and changes
// direction by a bounded turn per step. Robots do not collide with each other.
//
// A step: every robot that is not stopped first turns by its commanded turn
// (set_turn / steer_toward; the command holds for every later step until it
// is set again), then rolls speed * step_s along its new heading.
//
// Walls: a robot whose roll would leave the field stops where its path meets
// the border (it does not slide along the wall) and keeps its heading. While
// that heading points out of the field it stays at the wall; once it has
// turned to point along or into the field it rolls on.
//
// Cheap and allocation-free per step (learners run it in their inner loop).
class AbstractWorld {
 public:
  // Throws std::invalid_argument for a non-positive field size or step, a
  // negative speed or turn, or a robot outside the field.
  explicit AbstractWorld(AbstractWorldSpec spec);

  const AbstractWorldSpec& spec() const { return spec_; }
  std::size_t size() const { return spec_.robots.size(); }
  std::span<const AbstractRobot> robots() const { return spec_.robots; }

  // The turn applied at the start of every following step, clamped to
  // [-max_turn_rad, max_turn_rad] (positive: counter-clockwise).
  void set_turn(std::size_t robot, double turn_rad);
  double turn(std::size_t robot) const { return turns_[robot]; }
  // Sets the turn that points the robot at (x_m, y_m), or as near as one
  // step's turn allows; call it again each step to track the point. No turn
  // when the robot is already there.
  void steer_toward(std::size_t robot, double x_m, double y_m);
  // A stopped robot neither turns nor rolls (its commanded turn is kept).
  void stop(std::size_t robot, bool stopped);
  bool stopped(std::size_t robot) const { return stopped_[robot] != 0; }

  // The speed at a heading: speed_m_s, or the calibrated profile.
  double speed_at(double heading_rad) const;

  // Each robot turns, then rolls speed*step_s; stays inside the field.
  void step();
  double time_s() const { return time_s_; }
  std::size_t steps() const { return steps_; }

  // Displacement of the last step divided by step_s (zero before the first
  // step, for a stopped robot and for one held at the wall).
  double velocity_x_m_s(std::size_t robot) const { return velocity_[robot].x; }
  double velocity_y_m_s(std::size_t robot) const { return velocity_[robot].y; }

  // New robots (same checks as the constructor); time 0, turns cleared,
  // nobody stopped. The robot count may change.
  void reset(std::vector<AbstractRobot> robots);

 private:
  struct Velocity {
    double x = 0.0, y = 0.0;
  };
  void check_robots() const;
  void resize_state();

  AbstractWorldSpec spec_;
  std::vector<double> turns_;
  std::vector<char> stopped_;
  std::vector<Velocity> velocity_;
  double time_s_ = 0.0;
  std::size_t steps_ = 0;
};

// `angle_rad` wrapped into (-pi, pi].
double wrap_angle(double angle_rad);

}  // namespace icosa::sim::abstract
