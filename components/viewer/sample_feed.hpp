#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace icosa::components::viewer {

class SceneModel;

// The topics the viewer draws.
const std::vector<std::string>& viewed_topics();

// Decodes CDR samples of the viewed topics (from a live reader or a bag) into the scene model.
class SampleFeed {
 public:
  explicit SampleFeed(SceneModel& model);
  ~SampleFeed();
  // false when the topic is not viewed or the bytes are no sample of its type.
  bool feed(std::string_view topic, std::span<const std::uint8_t> cdr);

 private:
  struct Decoder;  // a topic's codec and the model's handler of its samples
  SceneModel& model_;
  std::map<std::string, std::unique_ptr<Decoder>, std::less<>> decoders_;
};

}  // namespace icosa::components::viewer
