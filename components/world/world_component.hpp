#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "components/finite_sample.hpp"
#include "components/runtime/component.hpp"
#include "components/world/world_sensors.hpp"
#include "components/world/world_stepper.hpp"
#include "sim/world/world.hpp"

namespace icosa::components::world {

// The world a `world` component hosts without a world_file: one superball
// on its hull face 0, centre at 0.7 m.
sim::world::WorldSpec default_world_spec();

// Puts a Simbody world on DDS: steps it, publishes clock, ground_truth and
// muscle_state at their rates (in sim time), and applies muscle_command
// samples to the addressed robots' motors.
//
// Parameters: world_file (a world YAML; default: one superball on its face
// 0), robot_ids (the DDS robot_id of each world robot; default 0..N-1),
// state_rate_hz 50, clock_rate_hz 100, real_time_factor 1 (0: as fast as
// possible), duration_s 0 (0: no end; else stop stepping at that sim time),
// sensors true (the end caps' end_cap_sensors, battery_state and beacon_ranges, as the world
// file's `sensors:` configures them: sim/sensors/sensor_file.hpp; false: none).
// It keeps pace on the wall clock, so host it with `clock: wall`.
//
// Lockstep (lockstep_robot_ids, lockstep_period_s 0.1): at every multiple of the period
// the world stops until each listed robot has a muscle_command stamped at that instant (or
// later), republishing the clock and robot states while it waits, and ignores a robot's
// commands stamped at or before one already applied (resent duplicates). A controller that
// commands on the clock then acts at exactly the steps a headless run uses, so the run on
// DDS is the headless run, to the last digit.
//
// simulate [i, ...]: step only these robots of the world file (default: all); their
// robot_ids default to the same numbers. Robots from elsewhere and other worlds: external_robot_ids
// lists the robots of the mission this world does not simulate (real robots, robots of another
// vendor's DDS); with any, the world refuses a real_time_factor other than 1 (they move on the wall
// clock, so the mission must too). follow_clock true: another world is the mission's one clock
// source; this one publishes no clock and steps to the sim time it reads on `clock` (robot ids of
// the worlds disjoint). At activation the world reports the robot ids it simulates on
// component_status; a ground_truth for one of them from another writer, or for an external
// robot from a second writer, is reported as a conflict (component_status error), once per
// robot and writer.
//
// Untrusted input (muscle_command comes from any program on the domain): a command with a
// target that is not finite (NaN, infinity; any of its 24, masked or not) is dropped whole,
// as if it never came (in lockstep it does not count as the robot's command for the instant),
// counted, and reported as a component_status warning at the first of each robot. The
// robot keeps its last targets; the world and every other robot go on.
class WorldComponent final : public runtime::Component {
 public:
  using Component::Component;
  ~WorldComponent() override;

  // Sim time reached so far (read from callbacks, or after shutdown).
  double sim_time_s() const { return world_ ? world_->time_s() : 0.0; }
  // muscle_command samples for this world's robots dropped as not finite (any thread).
  long dropped_commands() const { return dropped_commands_.total(); }

 private:
  void on_configure(runtime::Parameters& params) override;
  void on_activate() override;
  void tick();
  void step_and_publish(long taken);
  void publish_clock();
  void publish_states();
  void on_command(const msg::MuscleCommand& command);
  // Whether a command's model (when it says one) is robot `robot`'s; reports the first
  // mismatch per robot.
  bool model_fits(const msg::MuscleCommand& command, std::size_t robot);
  void on_state_seen(const msg::GroundTruth& state, const runtime::SampleSource& source);
  // It watches ground_truth for other writers of its robots (conflicts).
  bool observes_ground_truth() const override { return true; }
  // Lockstep: whether every listed robot has been commanded for the current step's instant.
  bool lockstep_ready();
  // on_configure's steps: the file's robots this world steps (`simulate`: their indices,
  // the default robot_ids; empty: all of them), lockstep and external robots.
  static std::vector<std::uint32_t> keep_simulated_robots(runtime::Parameters& params,
                                                          sim::world::WorldSpec& spec);
  void read_lockstep(runtime::Parameters& params, double step_s);
  void read_external_robots(runtime::Parameters& params);
  void read_sensors(runtime::Parameters& params, const std::filesystem::path& file,
                    const std::vector<std::uint32_t>& simulated);

  std::unique_ptr<sim::world::World> world_;
  std::vector<std::uint32_t> robot_ids_;
  std::map<std::uint32_t, std::size_t> index_of_;
  WorldStepper stepper_;
  std::map<std::uint32_t, std::int64_t> lockstep_commanded_ns_;  // per robot: latest stamp
  long lockstep_every_steps_ = 0;                                // 0: no lockstep
  std::chrono::steady_clock::time_point waiting_since_, states_published_at_;
  bool waiting_ = false, warned_ = false;
  std::vector<std::uint32_t> external_ids_;
  bool follow_clock_ = false;
  double followed_time_s_ = 0.0;
  std::map<std::uint32_t, runtime::SampleSource> external_sources_;  // first writer of each
  std::set<std::pair<std::uint32_t, runtime::SampleSource>> conflicts_reported_;
  DroppedSamples dropped_commands_;
  DroppedSamples mismatched_commands_;  // made for another model
  runtime::Publisher<msg::Clock> clock_out_;
  runtime::Publisher<msg::GroundTruth> state_out_;
  runtime::Publisher<msg::MuscleState> muscles_out_;
  runtime::Publisher<msg::WorldMap> map_out_;
  WorldSensors sensors_;
  SensorPublishers sensor_out_;
};

}  // namespace icosa::components::world
