#include "components/viewer/sample_feed.hpp"

#include "components/recorder/raw_sample_codec.hpp"
#include "components/runtime/topics.hpp"
#include "components/viewer/scene_model.hpp"

namespace icosa::components::viewer {
namespace {

template <class Message, void (SceneModel::*on_sample)(const Message&)>
void deliver(SceneModel& model, const void* sample) {
  (model.*on_sample)(*static_cast<const Message*>(sample));
}

// Each viewed topic and the model's handler of its samples.
struct Route {
  const char* topic;
  void (*deliver)(SceneModel&, const void*);
};
constexpr Route kRoutes[] = {
    {"world_map", &deliver<msg::WorldMap, &SceneModel::on_world_map>},
    {"ground_truth", &deliver<msg::GroundTruth, &SceneModel::on_ground_truth>},
    {"muscle_state", &deliver<msg::MuscleState, &SceneModel::on_muscle_state>},
    {"poi_set", &deliver<msg::PoiSet, &SceneModel::on_poi_set>},
    {"path", &deliver<msg::Path, &SceneModel::on_path>},
    {"task_assignment", &deliver<msg::TaskAssignment, &SceneModel::on_task_assignment>},
    {"mission_score", &deliver<msg::MissionScore, &SceneModel::on_mission_score>},
    {"clock", &deliver<msg::Clock, &SceneModel::on_clock>},
};

}  // namespace

struct SampleFeed::Decoder {
  recorder::RawSampleCodec codec;
  void (*deliver)(SceneModel&, const void*);
};

const std::vector<std::string>& viewed_topics() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Route& route : kRoutes) out.emplace_back(route.topic);
    return out;
  }();
  return names;
}

SampleFeed::SampleFeed(SceneModel& model) : model_(model) {
  for (const Route& route : kRoutes) {
    // The codec is neither copied nor moved: the decoder is built in place.
    decoders_.emplace(route.topic, std::unique_ptr<Decoder>(new Decoder{
                                       recorder::RawSampleCodec(*runtime::find_topic(route.topic)),
                                       route.deliver}));
  }
}

SampleFeed::~SampleFeed() = default;

bool SampleFeed::feed(std::string_view topic, std::span<const std::uint8_t> cdr) {
  const auto found = decoders_.find(topic);
  if (found == decoders_.end()) return false;
  Decoder& decoder = *found->second;
  if (!decoder.codec.deserialize(cdr, decoder.codec.sample())) return false;
  decoder.deliver(model_, decoder.codec.sample());
  return true;
}

}  // namespace icosa::components::viewer
