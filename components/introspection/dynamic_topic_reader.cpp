#include "components/introspection/dynamic_topic_reader.hpp"
#include "components/runtime/dds_qos.hpp"

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/TypeObjectFactory.h>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <stdexcept>

#include "components/introspection/dynamic_json.hpp"

namespace icosa::components::introspection {
namespace dds = eprosima::fastdds::dds;
namespace types = eprosima::fastrtps::types;

namespace {

types::DynamicType_ptr build_type(const runtime::TopicInfo& topic) {
  topic.register_type_object();
  auto* factory = types::TypeObjectFactory::get_instance();
  const std::string name(topic.type_name);
  const types::TypeIdentifier* identifier = factory->get_type_identifier(name, true);
  const types::TypeObject* object = factory->get_type_object(name, true);
  types::DynamicType_ptr type;
  if (identifier != nullptr && object != nullptr) {
    type = factory->build_dynamic_type(name, identifier, object);
  }
  if (!type) throw std::runtime_error("no type object for " + name);
  return type;
}

}  // namespace

DynamicTopicReader::DynamicTopicReader(runtime::Participant& participant,
                                       const runtime::TopicInfo& topic,
                                       std::optional<std::uint32_t> robot_id,
                                       SampleCallback on_sample)
    : participant_(participant), on_sample_(std::move(on_sample)), type_(build_type(topic)) {
  if (robot_id && !topic.has_robot_id) {
    throw std::invalid_argument("topic '" + std::string(topic.name) +
                                "' is not keyed by robot_id; --robot does not apply");
  }
  const dds::TypeSupport registered =
      participant_.register_type(dds::TypeSupport(new types::DynamicPubSubType(type_)));
  // One support per type name and participant: if this process already uses
  // the compiled type, its reader would hand compiled samples to DynamicData.
  if (dynamic_cast<types::DynamicPubSubType*>(registered.get()) == nullptr) {
    throw std::logic_error("this process already uses the compiled type " +
                           std::string(topic.type_name) +
                           "; read it with a typed subscription instead");
  }
  dds::Topic* dds_topic = participant_.topic(std::string(topic.name), std::string(topic.type_name));
  dds::TopicDescription* source = dds_topic;
  if (robot_id) {
    filter_ = participant_.robot_filter(dds_topic, *robot_id);
    source = filter_;
  }
  reader_ = participant_.subscriber()->create_datareader(source, runtime::reader_qos(topic.qos),
                                                         this, dds::StatusMask::data_available());
  if (reader_ == nullptr) {
    throw std::runtime_error("cannot create a reader on topic '" + std::string(topic.name) + "'");
  }
}

DynamicTopicReader::~DynamicTopicReader() {
  reader_->set_listener(nullptr);
  participant_.subscriber()->delete_datareader(reader_);
  if (filter_ != nullptr) participant_.delete_filter(filter_);
}

void DynamicTopicReader::on_data_available(dds::DataReader* reader) {
  auto* factory = types::DynamicDataFactory::get_instance();
  types::DynamicData* data = factory->create_data(type_);
  dds::SampleInfo info;
  while (reader->take_next_sample(data, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) on_sample_(to_json(*data));
  }
  factory->delete_data(data);
}

}  // namespace icosa::components::introspection
