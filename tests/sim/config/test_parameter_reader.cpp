// The one parameter reader: typed reads, ranges, unread keys with a suggestion, and the
// declarations a describing reader records.
#include "sim/config/parameter_reader.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace icosa::sim::config {
namespace {

ParameterReader reader_of(const std::string& yaml) {
  return ParameterReader(YamlField::load_string(yaml, "test.yaml").child("params"));
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "no error";
}

TEST(ParameterReader, ReadsTypesAndDefaults) {
  ParameterReader params = reader_of("params:\n  rate_hz: 2.5\n  ids: [1, 2]\n  on: true\n");
  EXPECT_EQ(params.get("rate_hz", 1.0), 2.5);
  EXPECT_EQ(params.get<std::vector<std::uint32_t>>("ids", {}), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_TRUE(params.get("on", false));
  EXPECT_EQ(params.get<std::string>("name", "x"), "x");
  EXPECT_NO_THROW(params.reject_unread());
}

TEST(ParameterReader, ChecksRanges) {
  ParameterReader params = reader_of("params:\n  a: 5\n  b: 0\n  c: -1\n  d: 2\n");
  EXPECT_NE(error_of([&] {
              params.get_in_range("a", 1.0, 0.0, 2.0);
            }).find("test.yaml:2:6: field 'params.a': value 5 is out of range [0, 2]"),
            std::string::npos);
  EXPECT_NE(error_of([&] { params.get_at_least("b", 3, 1); }).find("must be at least 1, got 0"),
            std::string::npos);
  EXPECT_NE(error_of([&] { params.get_positive("c", 1.0); }).find("must be positive"),
            std::string::npos);
  EXPECT_EQ(params.get_in_range<std::int64_t>("d", 0, 0, 10), 2);
}

TEST(ParameterReader, RequiredParameterIsNamed) {
  ParameterReader params = reader_of("params:\n  a: 1\n");
  EXPECT_NE(
      error_of([&] { params.require<int>("count"); }).find("missing required parameter 'count'"),
      std::string::npos);
  EXPECT_EQ(params.require<int>("a"), 1);
}

TEST(ParameterReader, UnreadKeyIsRefusedWithTheClosestKnownKey) {
  ParameterReader params = reader_of("params:\n  gamma: 0.9\n  gama: 0.8\n");
  params.get("gamma", 0.5);
  params.get("epsilon", 0.1);
  const std::string message = error_of([&] { params.reject_unread("this experiment"); });
  EXPECT_NE(message.find("test.yaml:3:3: field 'params.gama': unknown parameter (did you mean "
                         "'gamma'? this experiment reads: epsilon, gamma)"),
            std::string::npos)
      << message;
}

TEST(ParameterReader, FarOffKeyGetsNoSuggestion) {
  ParameterReader params = reader_of("params:\n  colour: red\n");
  params.get("rate_hz", 1.0);
  const std::string message = error_of([&] { params.reject_unread(); });
  EXPECT_NE(message.find("unknown parameter (this component reads: rate_hz)"), std::string::npos)
      << message;
}

TEST(ParameterReader, ClosestNameAllowsAThirdOfTheLetters) {
  EXPECT_EQ(closest_name("rat_hz", {"rate_hz", "seed"}), "rate_hz");
  EXPECT_EQ(closest_name("spead", {"speed", "steps"}), "speed");
  EXPECT_EQ(closest_name("xyz", {"rate_hz"}), "");
}

TEST(ParameterReader, DescribingRecordsEveryDeclarationInOrder) {
  ParameterReader params = ParameterReader::describing();
  EXPECT_EQ(params.get_in_range("rate_hz", 20.0, 0.1, 1000.0, "how often"), 20.0);
  EXPECT_EQ(params.require<std::vector<double>>("bounds_m", "the field", {0, 0, 1, 1}),
            (std::vector<double>{0, 0, 1, 1}));
  EXPECT_EQ(params.get_at_least("steps", 300, 1), 300);
  params.get<std::string>("name", "");
  params.get("rate_hz", 5.0);  // a second declaration keeps the first
  const auto& declared = params.declared();
  ASSERT_EQ(declared.size(), 4u);
  EXPECT_EQ(declared[0].key, "rate_hz");
  EXPECT_EQ(declared[0].type, "a number");
  EXPECT_EQ(declared[0].default_value, "20");
  EXPECT_EQ(declared[0].range, "[0.1, 1000]");
  EXPECT_EQ(declared[0].description, "how often");
  EXPECT_TRUE(declared[1].required);
  EXPECT_EQ(declared[1].type, "a list of numbers");
  EXPECT_EQ(declared[2].range, ">= 1");
  EXPECT_EQ(declared[3].default_value, "''");
  EXPECT_THROW(params.end_declarations(), ParametersDeclared);
  EXPECT_NO_THROW(reader_of("params: {}\n").end_declarations());
}

}  // namespace
}  // namespace icosa::sim::config
