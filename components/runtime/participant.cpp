#include "components/runtime/participant.hpp"
#include "components/runtime/dds_qos.hpp"

#include <unistd.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <charconv>
#include <cstdlib>
#include <stdexcept>

#include "components/runtime/fastdds_log_capture.hpp"
#include "components/runtime/log_publisher.hpp"
#include "components/runtime/security_properties.hpp"
#include "components/runtime/status_announcer.hpp"
#include "components/security/security_error.hpp"
#include "components/security/security_files.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::components::runtime {
namespace dds = eprosima::fastdds::dds;
namespace {

std::mutex process_mutex;
std::weak_ptr<Participant> process_participant;

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::string current;
  for (char c : text + ",") {
    if (c == ',') {
      if (!current.empty()) parts.push_back(current);
      current.clear();
    } else if (c != ' ') {
      current += c;
    }
  }
  return parts;
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0) return "unknown-host";
  return name;
}

}  // namespace

ParticipantConfig apply_environment(ParticipantConfig config) {
  if (const char* text = std::getenv("ICOSA_DOMAIN_ID"); text != nullptr && *text != '\0') {
    const std::string value(text);
    int id = 0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), id);
    if (error != std::errc() || end != value.data() + value.size()) {
      throw sim::config::ConfigError("ICOSA_DOMAIN_ID='" + value + "' is not a domain id (use 0-" +
                                     std::to_string(kMaxDomainId) + ")");
    }
    config.domain_id = id;
    config.domain_id_source = "ICOSA_DOMAIN_ID";
  }
  if (const char* text = std::getenv("ICOSA_PARTITIONS"); text != nullptr) {
    config.partitions = split_commas(text);
  }
  const char* dir = std::getenv("ICOSA_SECURITY_DIR");
  const char* identity = std::getenv("ICOSA_SECURITY_IDENTITY");
  const bool has_dir = dir != nullptr && *dir != '\0';
  const bool has_identity = identity != nullptr && *identity != '\0';
  if (has_dir != has_identity) {
    throw sim::config::ConfigError(
        "set both ICOSA_SECURITY_DIR and ICOSA_SECURITY_IDENTITY, or neither");
  }
  if (has_dir) config.security = SecurityConfig{dir, identity, "ICOSA_SECURITY_DIR"};
  return config;
}

void validate(const ParticipantConfig& config) {
  if (config.domain_id < 0 || config.domain_id > kMaxDomainId) {
    throw sim::config::ConfigError("domain id " + std::to_string(config.domain_id) + " (from " +
                                   config.domain_id_source + ") is out of range: use 0-" +
                                   std::to_string(kMaxDomainId));
  }
}

std::shared_ptr<Participant> Participant::make(const ParticipantConfig& config,
                                               dds::DomainParticipantListener* listener) {
  route_fastdds_log_to_stderr();
  validate(config);
  // Not make_shared: the constructor is private.
  std::shared_ptr<Participant> created(new Participant(config, listener));
  process_participant = created;
  return created;
}

std::shared_ptr<Participant> Participant::get_or_create(const ParticipantConfig& config) {
  std::lock_guard lock(process_mutex);
  if (auto existing = process_participant.lock()) {
    const auto identity = [](const ParticipantConfig& c) {
      return c.security ? c.security->dir + "/" + c.security->identity : std::string();
    };
    if (existing->config_.domain_id != config.domain_id ||
        existing->config_.partitions != config.partitions ||
        identity(existing->config_) != identity(config)) {
      throw std::logic_error("this process already has a participant on domain " +
                             std::to_string(existing->config_.domain_id) +
                             " with other partitions or security; a process has one "
                             "participant");
    }
    return existing;
  }
  return make(config, nullptr);
}

std::shared_ptr<Participant> Participant::create_with_listener(
    const ParticipantConfig& config, dds::DomainParticipantListener* listener) {
  std::lock_guard lock(process_mutex);
  if (!process_participant.expired()) {
    throw std::logic_error("this process already has a participant");
  }
  return make(config, listener);
}

Participant::Participant(const ParticipantConfig& config, dds::DomainParticipantListener* listener)
    : config_(config), node_id_(host_name() + "/" + std::to_string(getpid())) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(config.name + "/" + std::to_string(getpid()));
  // A new participant does not always hear the others answer its first announcements; it then
  // learns of them at their next periodic one (Fast DDS's default: every 3 s), and `icosa node
  // list --wait 1.5` missed one to four of four steady processes in 1-4 of 12 calls. Every 1 s
  // bounds that (measured: 24 of 24 calls saw all four); one small packet per second each.
  qos.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
      eprosima::fastrtps::Duration_t(1, 0);
  if (config.security) {
    // Checked here first: Fast DDS itself only refuses the participant, with log lines.
    security::check_security_files(config.security->dir, config.security->identity);
    for (auto& [name, value] : security_properties(
             security::security_files(config.security->dir, config.security->identity))) {
      qos.properties().properties().emplace_back(name, value);
    }
  }
  const FastddsLogCapture fastdds_errors;
  participant_ = factory->create_participant(
      static_cast<dds::DomainId_t>(config.domain_id), qos, listener,
      listener != nullptr ? dds::StatusMask::all() : dds::StatusMask::none());
  if (participant_ == nullptr) {
    const std::string where =
        "Fast DDS could not create a participant on domain " + std::to_string(config.domain_id);
    const std::string reason = fastdds_errors.last_error("SECURITY");
    if (!config.security) {
      throw std::runtime_error(where + (reason.empty() ? std::string() : ": " + reason));
    }
    // Our checks passed, yet Fast DDS refuses the files (permissions that allow nothing, say):
    // the user's to fix, as a bad file is.
    throw security::SecurityError(
        where + " with the security identity '" + config.security->identity + "' of " +
        config.security->dir + ": " +
        (reason.empty() ? std::string("Fast DDS logged no reason") : reason));
  }
  dds::PublisherQos publisher_qos = dds::PUBLISHER_QOS_DEFAULT;
  dds::SubscriberQos subscriber_qos = dds::SUBSCRIBER_QOS_DEFAULT;
  for (const auto& partition : config.partitions) {
    publisher_qos.partition().push_back(partition.c_str());
    subscriber_qos.partition().push_back(partition.c_str());
  }
  publisher_ = participant_->create_publisher(publisher_qos);
  subscriber_ = participant_->create_subscriber(subscriber_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    factory->delete_participant(participant_);
    throw std::runtime_error("Fast DDS could not create the publisher or subscriber");
  }
}

Participant::~Participant() {
  announcer_.reset();
  log_publisher_.reset();
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* Participant::topic(std::string_view name, const MessageType& type) {
  std::lock_guard lock(mutex_);
  const std::string type_name(type.type_name);
  if (!registered_types_.count(type_name)) {
    type.register_type_object();
    register_type_locked(dds::TypeSupport(static_cast<dds::TopicDataType*>(type.make_support())));
  }
  return topic_locked(std::string(name), type_name);
}

dds::TypeSupport Participant::register_type(dds::TypeSupport type) {
  std::lock_guard lock(mutex_);
  const std::string name = type.get_type_name();
  if (!registered_types_.count(name)) register_type_locked(std::move(type));
  return registered_types_.at(name);
}

void Participant::register_type_locked(dds::TypeSupport type) {
  // Type information in discovery makes some other vendors' writers refuse
  // our readers (see FACTS.md); matching by type name is enough for us.
  type->auto_fill_type_information(false);
  // Nor type objects: a discovery listener receiving them makes Fast DDS 2.9
  // build dynamic types on its receive thread, which crashed `topic list`.
  type->auto_fill_type_object(false);
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("Fast DDS refused to register type " + type.get_type_name());
  }
  registered_types_.emplace(type.get_type_name(), type);
}

dds::Topic* Participant::topic(const std::string& name, const std::string& type_name) {
  std::lock_guard lock(mutex_);
  return topic_locked(name, type_name);
}

dds::Topic* Participant::topic_locked(const std::string& name, const std::string& type_name) {
  if (auto found = topics_.find(name); found != topics_.end()) {
    if (found->second->get_type_name() != type_name) {
      throw std::logic_error("topic '" + name + "' has type " + found->second->get_type_name() +
                             ", not " + type_name);
    }
    return found->second;
  }
  dds::Topic* created = participant_->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) {
    throw std::runtime_error("Fast DDS could not create topic '" + name + "' of type " + type_name);
  }
  topics_.emplace(name, created);
  return created;
}

dds::ContentFilteredTopic* Participant::robot_filter(dds::Topic* topic, std::uint32_t robot_id) {
  std::lock_guard lock(mutex_);
  const std::string name = std::string(topic->get_name()) + "/robot_" + std::to_string(robot_id) +
                           "/" + std::to_string(filter_count_++);
  dds::ContentFilteredTopic* filter = participant_->create_contentfilteredtopic(
      name, topic, "robot_id = %0", {std::to_string(robot_id)});
  if (filter == nullptr) {
    throw std::runtime_error("Fast DDS could not create a robot_id filter on topic '" +
                             std::string(topic->get_name()) + "'");
  }
  return filter;
}

void Participant::delete_filter(dds::ContentFilteredTopic* filter) {
  std::lock_guard lock(mutex_);
  participant_->delete_contentfilteredtopic(filter);
}

LogPublisher& Participant::log_publisher() {
  // Not under mutex_, as for the announcer.
  std::call_once(log_once_, [this] { log_publisher_ = std::make_unique<LogPublisher>(*this); });
  return *log_publisher_;
}

dds::DataWriter* Participant::create_async_writer(dds::Topic* topic, QosPreset qos) {
  auto writer_settings = writer_qos(qos);
  writer_settings.publish_mode().kind = dds::ASYNCHRONOUS_PUBLISH_MODE;
  dds::DataWriter* writer = publisher_->create_datawriter(topic, writer_settings);
  if (writer == nullptr) {
    throw std::runtime_error("cannot create the writer of topic '" + topic->get_name() + "'");
  }
  return writer;
}

StatusAnnouncer& Participant::status_announcer() {
  // Not under mutex_: the announcer creates its topic through this object.
  std::call_once(announcer_once_,
                 [this] { announcer_ = std::make_unique<StatusAnnouncer>(*this); });
  return *announcer_;
}

}  // namespace icosa::components::runtime
