#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace icosa::components::recorder {

// A bag is one SQLite file in the layout of rosbag2's sqlite3 storage (schema 3): tables
// `topics`, `messages` (indexed by timestamp) and `metadata`. Each message is the sample's
// serialized CDR bytes as they travel on DDS (4-byte encapsulation header first) with the
// time the recorder received it, in ns since the Unix epoch.
inline constexpr int kBagSchemaVersion = 3;

struct BagTopic {
  std::int64_t id = 0;  // assigned by the bag
  std::string name;     // "robot_state"
  std::string type;     // the IDL type name, "icosa::msg::RobotState"
  std::string serialization_format = "cdr";
  std::string offered_qos;  // YAML, as rosbag2 keeps offered_qos_profiles
};

struct BagMessage {
  std::int64_t topic_id = 0;
  std::int64_t timestamp_ns = 0;
  std::vector<std::uint8_t> data;
};

}  // namespace icosa::components::recorder
