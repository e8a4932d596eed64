#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "components/runtime/topics.hpp"

namespace icosa::components::runtime {

class LogPublisher;
class StatusAnnouncer;

// Domain ids above this make Fast DDS compute UDP ports beyond 65535.
inline constexpr int kMaxDomainId = 232;

// DDS Security for a participant: a directory `icosa security init` wrote and the identity
// (one of the participants it named) this process authenticates as.
struct SecurityConfig {
  std::string dir;
  std::string identity;
  std::string source;  // where it was set ("file.yaml:4", "ICOSA_SECURITY_DIR"), for errors
};

struct ParticipantConfig {
  int domain_id = 0;
  // Publisher/subscriber partitions; empty is the default partition.
  std::vector<std::string> partitions;
  // Participant name seen by other tools (the process id is appended).
  std::string name = "icosa";
  // Where domain_id came from, for error messages ("default", a file, ...).
  std::string domain_id_source = "default";
  // Authentication, access control and encryption (DDS Security); none when unset.
  std::optional<SecurityConfig> security;
};

// Applies ICOSA_DOMAIN_ID, ICOSA_PARTITIONS (comma separated) and ICOSA_SECURITY_DIR with
// ICOSA_SECURITY_IDENTITY (both or neither) over `config`.
// Throws sim::config::ConfigError for a value that is not a domain id.
ParticipantConfig apply_environment(ParticipantConfig config);
// Throws sim::config::ConfigError when the domain id is outside 0..kMaxDomainId.
void validate(const ParticipantConfig& config);

// The process's one DomainParticipant, shared by every component it hosts,
// with one DDS publisher and one subscriber carrying the configured
// partitions. Creating a participant is slow (tens of ms, ~9 threads), so a
// process makes one and reuses it; topics and types are registered once.
class Participant {
 public:
  // The process's participant: created on first use; later calls must ask
  // for the same domain and partitions (else std::logic_error).
  static std::shared_ptr<Participant> get_or_create(const ParticipantConfig& config);
  // Creates the process's participant with a discovery listener (tools such
  // as `icosa topic list`); std::logic_error if one exists already.
  static std::shared_ptr<Participant> create_with_listener(
      const ParticipantConfig& config, eprosima::fastdds::dds::DomainParticipantListener* listener);

  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  const ParticipantConfig& config() const { return config_; }
  eprosima::fastdds::dds::DomainParticipant* native() { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }

  // The topic `name` of `type`, registering the type on first use.
  eprosima::fastdds::dds::Topic* topic(std::string_view name, const MessageType& type);
  template <class Message>
  eprosima::fastdds::dds::Topic* topic(const TopicSpec<Message>& spec) {
    return topic(spec.name, message_type<Message>());
  }

  // Registers a type support (e.g. a dynamic type) once, and returns the
  // support registered under its name: a second support of the same name is
  // not registered, and the first one is returned.
  eprosima::fastdds::dds::TypeSupport register_type(eprosima::fastdds::dds::TypeSupport type);
  // The topic `name` of a registered type.
  eprosima::fastdds::dds::Topic* topic(const std::string& name, const std::string& type_name);

  // A content-filtered view of `topic` that passes only `robot_id`.
  eprosima::fastdds::dds::ContentFilteredTopic* robot_filter(eprosima::fastdds::dds::Topic* topic,
                                                             std::uint32_t robot_id);
  void delete_filter(eprosima::fastdds::dds::ContentFilteredTopic* filter);

  // Publishes this process's component lifecycle states (topic component_status).
  StatusAnnouncer& status_announcer();
  // Publishes this process's components' log lines (topic log); created on first use.
  LogPublisher& log_publisher();

  // A writer that publishes asynchronously, for writes from component callbacks: a write
  // delivered in the caller's thread could wait on a DDS lock held by a thread that is
  // delivering to that very component. Throws when Fast DDS refuses it.
  eprosima::fastdds::dds::DataWriter* create_async_writer(eprosima::fastdds::dds::Topic* topic,
                                                          QosPreset qos);

  // "<host>/<pid>": how tools name this process.
  const std::string& node_id() const { return node_id_; }

 private:
  Participant(const ParticipantConfig& config,
              eprosima::fastdds::dds::DomainParticipantListener* listener);
  static std::shared_ptr<Participant> make(
      const ParticipantConfig& config, eprosima::fastdds::dds::DomainParticipantListener* listener);
  void register_type_locked(eprosima::fastdds::dds::TypeSupport type);
  eprosima::fastdds::dds::Topic* topic_locked(const std::string& name,
                                              const std::string& type_name);

  ParticipantConfig config_;
  std::string node_id_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::TypeSupport> registered_types_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  int filter_count_ = 0;
  std::once_flag announcer_once_;
  std::unique_ptr<StatusAnnouncer> announcer_;
  std::once_flag log_once_;
  std::unique_ptr<LogPublisher> log_publisher_;
};

}  // namespace icosa::components::runtime
