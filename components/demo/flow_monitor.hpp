#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "components/runtime/component.hpp"

namespace icosa::components::demo {

// Counts what flows on the robot topics (per topic and robot), reports it
// every report_period_s, and on shutdown prints a summary and, when
// summary_file is set, writes it as JSON. With robot_id set it subscribes
// through a robot_id content filter and sees only that robot.
//
// Parameters: report_period_s 2 (0: only the final summary), robot_id (all
// robots when absent), summary_file "".
class FlowMonitor final : public runtime::Component {
 public:
  using Component::Component;

  struct TopicFlow {
    std::map<std::uint32_t, std::uint64_t> samples_per_robot;
    std::uint64_t total = 0;
  };
  // Counts so far, by topic name (read after shutdown, or from callbacks).
  const std::map<std::string, TopicFlow>& flows() const { return flows_; }

 private:
  void on_configure(runtime::Parameters& params) override;
  // It counts what the robots publish, truth included: a monitor, not a controller.
  bool observes_ground_truth() const override { return true; }
  void on_finish() override;
  void count(const std::string& topic, std::uint32_t robot_id);
  std::string summary_line() const;
  void write_summary_file() const;

  std::map<std::string, TopicFlow> flows_;
  std::optional<double> last_rest_length_m_;
  std::optional<double> last_target_m_;
  std::string summary_file_;
};

}  // namespace icosa::components::demo
