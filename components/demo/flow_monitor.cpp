#include "components/demo/flow_monitor.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "sim/config/atomic_file.hpp"

namespace icosa::components::demo {

void FlowMonitor::on_configure(runtime::Parameters& params) {
  const double report_period_s = params.get_in_range("report_period_s", 2.0, 0.0, 1e6);
  summary_file_ = params.get<std::string>("summary_file", "");
  runtime::SubscriptionOptions options;
  if (params.has("robot_id")) options.robot_id = params.get<std::uint32_t>("robot_id", 0);

  for (const char* topic : {"ground_truth", "muscle_state", "muscle_command"}) flows_[topic];
  create_subscription(
      runtime::topics::ground_truth,
      [this](const msg::GroundTruth& state) { count("ground_truth", state.robot_id()); }, options);
  create_subscription(
      runtime::topics::muscle_state,
      [this](const msg::MuscleState& state) {
        count("muscle_state", state.robot_id());
        last_rest_length_m_ = state.rest_lengths_m()[0];
      },
      options);
  create_subscription(
      runtime::topics::muscle_command,
      [this](const msg::MuscleCommand& command) {
        count("muscle_command", command.robot_id());
        last_target_m_ = command.target_rest_lengths_m()[0];
      },
      options);
  if (report_period_s > 0.0) {
    create_timer(runtime::from_seconds(report_period_s), [this] { log(summary_line()); });
  }
}

void FlowMonitor::count(const std::string& topic, std::uint32_t robot_id) {
  TopicFlow& flow = flows_[topic];
  ++flow.samples_per_robot[robot_id];
  ++flow.total;
}

std::string FlowMonitor::summary_line() const {
  std::string line;
  for (const auto& [topic, flow] : flows_) {
    line += fmt::format("{}{}: {} samples from {} robots", line.empty() ? "" : " | ", topic,
                        flow.total, flow.samples_per_robot.size());
  }
  if (last_rest_length_m_ && last_target_m_) {
    line += fmt::format(" | muscle 0: rest {:.3f} m, target {:.3f} m", *last_rest_length_m_,
                        *last_target_m_);
  }
  return line;
}

void FlowMonitor::on_finish() {
  fmt::print("\nWhat flowed (seen by '{}'):\n", name());
  fmt::print("  {:<16} {:>8}  {}\n", "topic", "samples", "per robot");
  for (const auto& [topic, flow] : flows_) {
    std::string per_robot;
    for (const auto& [robot, samples] : flow.samples_per_robot) {
      per_robot += fmt::format("{}{}: {}", per_robot.empty() ? "" : ", ", robot, samples);
    }
    fmt::print("  {:<16} {:>8}  {}\n", topic, flow.total, per_robot.empty() ? "-" : per_robot);
  }
  if (!summary_file_.empty()) write_summary_file();
}

void FlowMonitor::write_summary_file() const {
  nlohmann::json summary;
  for (const auto& [topic, flow] : flows_) {
    nlohmann::json per_robot = nlohmann::json::object();
    for (const auto& [robot, samples] : flow.samples_per_robot) {
      per_robot[std::to_string(robot)] = samples;
    }
    summary["topics"][topic] = {{"samples", flow.total}, {"per_robot", per_robot}};
  }
  const std::filesystem::path target(summary_file_);
  sim::config::write_file_atomically(target, summary.dump(2) + "\n");
  fmt::print("  summary written to {}\n", target.string());
}

}  // namespace icosa::components::demo
