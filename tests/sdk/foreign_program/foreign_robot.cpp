// A robot's own software on plain Fast DDS (no icosa): it publishes its ground_truth and
// counts the muscle_command samples addressed to it, with the topic names, types and QoS
// that docs/runtime.md states.
//   foreign_robot DOMAIN ROBOT_ID SECONDS
// Exits 0 when at least one muscle_command for ROBOT_ID arrived.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "ground_truthPubSubTypes.h"
#include "muscle_commandPubSubTypes.h"
#ifdef WITH_TYPE_OBJECTS
#include "ground_truthTypeObject.h"
#include "muscle_commandTypeObject.h"
#endif

using namespace eprosima::fastdds::dds;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: foreign_robot DOMAIN ROBOT_ID SECONDS\n");
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const unsigned robot_id = static_cast<unsigned>(std::atoi(argv[2]));
  const double seconds = std::atof(argv[3]);

#ifdef WITH_TYPE_OBJECTS
  registerground_truthTypes();  // the type objects of -typeobject
  registermuscle_commandTypes();
#endif
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipant* participant = factory->create_participant(domain, PARTICIPANT_QOS_DEFAULT);
  TypeSupport state_type(new icosa::msg::GroundTruthPubSubType());
  TypeSupport command_type(new icosa::msg::MuscleCommandPubSubType());
  // Keep the type objects local (for filters evaluated here), out of discovery: Cyclone DDS
  // rejects readers that send type information, and Fast DDS 2.9 can crash building dynamic
  // types from type objects it receives (docs/runtime.md).
  for (TypeSupport* type : {&state_type, &command_type}) {
    (*type)->auto_fill_type_information(false);
    (*type)->auto_fill_type_object(false);
  }
  state_type.register_type(participant);
  command_type.register_type(participant);
  Topic* state_topic =
      participant->create_topic("ground_truth", state_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* command_topic =
      participant->create_topic("muscle_command", command_type.get_type_name(), TOPIC_QOS_DEFAULT);

  // ground_truth: sensor_data = best effort, volatile, keep last 5.
  DataWriterQos writer_qos = DATAWRITER_QOS_DEFAULT;
  writer_qos.reliability().kind = BEST_EFFORT_RELIABILITY_QOS;
  writer_qos.durability().kind = VOLATILE_DURABILITY_QOS;
  writer_qos.history().kind = KEEP_LAST_HISTORY_QOS;
  writer_qos.history().depth = 5;
  Publisher* publisher = participant->create_publisher(PUBLISHER_QOS_DEFAULT);
  DataWriter* writer = publisher->create_datawriter(state_topic, writer_qos);

  // muscle_command: command = reliable, volatile, keep last 10.
  DataReaderQos reader_qos = DATAREADER_QOS_DEFAULT;
  reader_qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  reader_qos.durability().kind = VOLATILE_DURABILITY_QOS;
  reader_qos.history().kind = KEEP_LAST_HISTORY_QOS;
  reader_qos.history().depth = 10;
  Subscriber* subscriber = participant->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  DataReader* reader = subscriber->create_datareader(command_topic, reader_qos);
  if (writer == nullptr || reader == nullptr) {
    std::fprintf(stderr, "foreign_robot: cannot create the writer or the reader\n");
    return 1;
  }

  icosa::msg::GroundTruth state;
  state.robot_id(robot_id);
  state.body_velocity().linear_m_s().x(0.5);
  state.base_face(-1);
  int commands = 0;
  int published = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    const double t =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.stamp().sec(static_cast<int32_t>(t));
    state.stamp().nanosec(static_cast<uint32_t>((t - static_cast<int32_t>(t)) * 1e9));
    state.body_pose().position_m().x(0.5 * t);
    state.body_pose().orientation().w(1.0);
    if (writer->write(&state)) ++published;
    icosa::msg::MuscleCommand command;
    SampleInfo info;
    while (reader->take_next_sample(&command, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && command.robot_id() == robot_id) ++commands;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::printf("foreign_robot: published %d ground_truth, received %d muscle_command for robot %u\n",
              published, commands, robot_id);
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return commands > 0 ? 0 : 1;
}
