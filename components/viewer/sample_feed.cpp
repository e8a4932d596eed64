#include "components/viewer/sample_feed.hpp"

#include "components/recorder/raw_sample_codec.hpp"
#include "components/runtime/topics.hpp"
#include "components/viewer/scene_model.hpp"

namespace icosa::viewer {
namespace dds = eprosima::fastdds::dds;

const std::vector<std::string>& viewed_topics() {
  static const std::vector<std::string> names{"world_map",     "robot_state", "muscle_state",
                                              "poi_set",       "path",        "task_assignment",
                                              "mission_score", "clock"};
  return names;
}

SampleFeed::SampleFeed(SceneModel& model) : model_(model) {
  for (const auto& name : viewed_topics()) {
    const runtime::TopicInfo* info = runtime::find_topic(name);
    codecs_.emplace(name, std::make_unique<recorder::RawSampleCodec>(dds::TypeSupport(
                              static_cast<dds::TopicDataType*>(info->type->make_support()))));
  }
}

SampleFeed::~SampleFeed() = default;

bool SampleFeed::feed(std::string_view topic, std::span<const std::uint8_t> cdr) {
  const auto found = codecs_.find(topic);
  if (found == codecs_.end()) return false;
  recorder::RawSampleCodec& codec = *found->second;
  if (!codec.deserialize(cdr, codec.sample())) return false;
  void* sample = codec.sample();
  if (topic == "robot_state") {
    model_.on_robot_state(*static_cast<msg::RobotState*>(sample));
  } else if (topic == "muscle_state") {
    model_.on_muscle_state(*static_cast<msg::MuscleState*>(sample));
  } else if (topic == "world_map") {
    model_.on_world_map(*static_cast<msg::WorldMap*>(sample));
  } else if (topic == "poi_set") {
    model_.on_poi_set(*static_cast<msg::PoiSet*>(sample));
  } else if (topic == "path") {
    model_.on_path(*static_cast<msg::Path*>(sample));
  } else if (topic == "task_assignment") {
    model_.on_task_assignment(*static_cast<msg::TaskAssignment*>(sample));
  } else if (topic == "mission_score") {
    model_.on_mission_score(*static_cast<msg::MissionScore*>(sample));
  } else if (topic == "clock") {
    model_.on_clock(*static_cast<msg::Clock*>(sample));
  }
  return true;
}

}  // namespace icosa::viewer
