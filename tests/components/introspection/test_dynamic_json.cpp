// The dynamic-data walker behind `icosa topic echo`: a sample serialized with
// the compiled type and read back as dynamic data gives every field.
#include "components/introspection/dynamic_json.hpp"

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/TypeObjectFactory.h>
#include <gtest/gtest.h>

#include "components/runtime/message_traits.hpp"
#include "components/runtime/topics.hpp"

namespace icosa::components::introspection {
namespace {

namespace types = eprosima::fastrtps::types;

// Serializes `sample` with its compiled type and converts it back through the
// type object, as a remote tool would see it.
template <class Message>
nlohmann::ordered_json through_dynamic_data(Message sample, const char* topic_name) {
  const runtime::TopicInfo* topic = runtime::find_topic(topic_name);
  topic->register_type_object();
  auto* objects = types::TypeObjectFactory::get_instance();
  const std::string name(topic->type_name);
  types::DynamicType_ptr type = objects->build_dynamic_type(
      name, objects->get_type_identifier(name, true), objects->get_type_object(name, true));
  typename runtime::MessageTraits<Message>::PubSubType compiled;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      compiled.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(compiled.serialize(&sample, &payload));
  types::DynamicPubSubType dynamic(type);
  types::DynamicData* data = types::DynamicDataFactory::get_instance()->create_data(type);
  EXPECT_TRUE(dynamic.deserialize(&payload, data));
  nlohmann::ordered_json json = to_json(*data);
  types::DynamicDataFactory::get_instance()->delete_data(data);
  return json;
}

TEST(DynamicJson, GroundTruthKeepsEveryFieldInOrder) {
  msg::GroundTruth state;
  state.robot_id(7);
  state.stamp().sec(12);
  state.stamp().nanosec(345);
  state.body_pose().position_m().z(0.65);
  state.rod_end_positions_m()[2].y(1.25);
  state.rod_end_in_contact()[4] = true;
  state.rod_end_contact_force_n()[11] = 9.5;
  state.base_face(-1);
  const auto json = through_dynamic_data(state, "ground_truth");
  EXPECT_EQ(json["robot_id"], 7);
  EXPECT_EQ(json["stamp"]["sec"], 12);
  EXPECT_EQ(json["stamp"]["nanosec"], 345);
  EXPECT_DOUBLE_EQ(json["body_pose"]["position_m"]["z"].get<double>(), 0.65);
  ASSERT_EQ(json["rod_end_positions_m"].size(), 12u);
  EXPECT_DOUBLE_EQ(json["rod_end_positions_m"][2]["y"].get<double>(), 1.25);
  EXPECT_EQ(json["rod_end_in_contact"][4], true);
  EXPECT_EQ(json["rod_end_in_contact"][3], false);
  EXPECT_DOUBLE_EQ(json["rod_end_contact_force_n"][11].get<double>(), 9.5);
  EXPECT_EQ(json["base_face"], -1);
  EXPECT_EQ(json["rod_end_on_obstacle"].size(), 12u);
  EXPECT_EQ(json["robot_contacts"], 0);
  // Declaration order, as in idl/ground_truth.idl.
  std::vector<std::string> keys;
  for (auto it = json.begin(); it != json.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"robot_id", "stamp", "body_pose", "body_velocity",
                                            "rod_end_positions_m", "rod_end_in_contact",
                                            "rod_end_contact_force_n", "base_face",
                                            "rod_end_on_obstacle", "robot_contacts"}));
}

TEST(DynamicJson, SequencesStringsAndEnums) {
  msg::PoiSet pois;
  pois.observation_radius_m(3.0);
  for (std::uint32_t i = 0; i < 2; ++i) {
    msg::Poi poi;
    poi.poi_id(10 + i);
    poi.value(0.5 * i);
    pois.pois().push_back(poi);
  }
  const auto poi_json = through_dynamic_data(pois, "poi_set");
  ASSERT_EQ(poi_json["pois"].size(), 2u);
  EXPECT_EQ(poi_json["pois"][1]["poi_id"], 11);
  EXPECT_DOUBLE_EQ(poi_json["observation_radius_m"].get<double>(), 3.0);

  msg::ComponentStatus status;
  status.node("host/42");
  status.component_name("robots");
  status.state(msg::LifecycleState::ACTIVE);
  const auto status_json = through_dynamic_data(status, "component_status");
  EXPECT_EQ(status_json["node"], "host/42");
  EXPECT_EQ(status_json["component_name"], "robots");
  EXPECT_EQ(status_json["state"], "ACTIVE");
}

TEST(DynamicJson, ReadableTextPutsFlatValuesOnOneLine) {
  const nlohmann::ordered_json sample = {
      {"robot_id", 3},
      {"stamp", {{"sec", 1}, {"nanosec", 2}}},
      {"lengths_m", {0.5, 0.75}},
      {"ends", nlohmann::ordered_json::array({{{"x", 1}}, {{"x", 2}}})},
  };
  EXPECT_EQ(to_readable_text(sample),
            "robot_id: 3\n"
            "stamp: {sec: 1, nanosec: 2}\n"
            "lengths_m: [0.5, 0.75]\n"
            "ends:\n"
            "  - {x: 1}\n"
            "  - {x: 2}\n");
}

}  // namespace
}  // namespace icosa::components::introspection
