#pragma once

#include <string>
#include <string_view>

namespace icosa::components::runtime {

// Named QoS presets. Every topic has one; its writers and readers both use it,
// so they always match.
enum class QosPreset {
  // Streams of measurements: best effort, keep last 5 per robot, volatile.
  // A late or lost sample is superseded by the next one.
  sensor_data,
  // Commands and decisions: reliable, keep last 10 per robot, volatile.
  command,
  // Configuration that late joiners must still get (POIs, component status):
  // reliable, transient local, keep last 1 per instance.
  latched,
  // Log lines: reliable, volatile, keep last 100 (bursts of lines are not lost).
  log,
};

std::string_view to_string(QosPreset preset);

// A preset in words, for documentation and tools: "best effort", "volatile", "keep last 5".
struct QosDescription {
  std::string reliability;
  std::string durability;
  std::string history;
};
QosDescription describe(QosPreset preset);

}  // namespace icosa::components::runtime
