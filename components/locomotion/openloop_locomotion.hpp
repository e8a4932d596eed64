#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include "components/locomotion/robot_track.hpp"
#include "components/runtime/component.hpp"
#include "coordination/locomotion/openloop/openloop_player.hpp"

namespace icosa::components::locomotion {

// Plays an open-loop policy (best_policy.yaml of `icosa learn roll`) on one robot over DDS:
// on each clock sample it commands the targets of the latest control instant it has not
// commanded yet (stamped with that instant), and resends a command when the clock repeats
// its instant (a world in lockstep waiting for it). It starts commanding once it has seen
// its robot's state, so it knows where the robot started.
//
// Parameters: policy_file (required), robot_id 0, summary_file "" (else written at shutdown:
// the robot's start and last centre of mass as seen on robot_state, distance_m, commands).
// Subscribes clock and robot_state; publishes muscle_command. Hosted with any clock: it
// follows the world's clock topic itself.
class OpenLoopLocomotion final : public runtime::Component {
 public:
  using Component::Component;

  // What it has seen (read after shutdown, or from callbacks).
  double distance_m() const;
  // Readable from any thread while it runs.
  long commands_sent() const { return commands_.load(); }
  double last_state_time_s() const { return last_state_time_s_.load(); }

 private:
  void on_configure(runtime::Parameters& params) override;
  void on_finish() override;
  void on_clock(const msg::Clock& clock);
  void on_state(const msg::RobotState& state);
  void command(long instant);
  void write_summary() const;

  std::optional<coordination::locomotion::openloop::OpenLoopPlayer> player_;
  std::string policy_file_;
  std::string model_name_;  // the policy's model: its commands say so
  std::string summary_file_;
  std::uint32_t robot_id_ = 0;
  std::uint32_t mask_ = 0;
  long last_instant_ = -1;
  std::atomic<long> commands_{0};
  std::atomic<double> last_state_time_s_{-1.0};
  RobotTrack track_;  // the latest state by stamp is its end
  runtime::Publisher<msg::MuscleCommand> out_;
};

}  // namespace icosa::components::locomotion
