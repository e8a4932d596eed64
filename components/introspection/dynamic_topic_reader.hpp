#pragma once

#include <fastrtps/types/DynamicTypePtr.h>
#include <cstdint>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>

#include "components/runtime/participant.hpp"
#include "components/runtime/topics.hpp"

namespace icosa::components::introspection {

// Reads any catalog topic by name without compiling against its type: the
// type is rebuilt from its XTypes type object as dynamic data and every
// sample is handed over as JSON (on the DDS listener thread: keep it short).
class DynamicTopicReader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using SampleCallback = std::function<void(nlohmann::ordered_json sample)>;

  DynamicTopicReader(runtime::Participant& participant, const runtime::TopicInfo& topic,
                     std::optional<std::uint32_t> robot_id, SampleCallback on_sample);
  ~DynamicTopicReader() override;

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

 private:
  runtime::Participant& participant_;
  SampleCallback on_sample_;
  eprosima::fastrtps::types::DynamicType_ptr type_;
  eprosima::fastdds::dds::ContentFilteredTopic* filter_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace icosa::components::introspection
