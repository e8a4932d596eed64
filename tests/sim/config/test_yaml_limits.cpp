// What a user's YAML may hold before anything reads it: the size of the text, the size of
// the tree with aliases expanded (a billion-laughs file is refused in milliseconds), its
// depth; non-finite numbers; files that never end.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "sim/config/config_error.hpp"
#include "sim/config/text_file.hpp"
#include "sim/config/yaml_bounds.hpp"
#include "sim/config/yaml_field.hpp"

namespace icosa::sim::config {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    YamlField::load_string(yaml, "f.yaml");
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

std::string laughs(int levels, int fan_out) {
  std::string text = "l0: &l0 x\n";
  for (int level = 1; level < levels; ++level) {
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int k = 0; k < fan_out; ++k) text += (k ? ", *l" : "*l") + std::to_string(level - 1);
    text += "]\n";
  }
  return text;
}

TEST(YamlLimits, ABillionLaughsIsRefusedQuickly) {
  const auto start = std::chrono::steady_clock::now();
  const std::string error = error_of(laughs(10, 10));
  EXPECT_NE(error.find("f.yaml:"), std::string::npos) << error;
  EXPECT_NE(error.find("expands to more than 200000 nodes"), std::string::npos) << error;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(YamlLimits, AWideListOfAliasesToALargeListIsCountedWhereItIsQueued) {
  std::string text = "big: &big [";
  for (int i = 0; i < 5000; ++i) text += i ? ",1" : "1";
  text += "]\nmany: [";
  for (int i = 0; i < 5000; ++i) text += i ? ",*big" : "*big";
  text += "]\n";
  EXPECT_NE(error_of(text).find("expands to more than"), std::string::npos);
}

TEST(YamlLimits, ModestAliasesAndRealFilesPass) {
  EXPECT_EQ(error_of(laughs(4, 10)), "");  // 1,111 nodes
  EXPECT_EQ(error_of("defaults: &d {a: 1, b: 2}\nx: *d\ny: *d\n"), "");
}

TEST(YamlLimits, DeepNestingIsRefused) {
  const std::string deep = std::string(100, '[') + std::string(100, ']');
  EXPECT_NE(error_of("x: " + deep).find("nests deeper than 64"), std::string::npos);
  EXPECT_EQ(error_of("x: " + std::string(30, '[') + std::string(30, ']')), "");
  // Deeper than yaml-cpp's own parser guard: still one ConfigError, not a crash.
  EXPECT_NE(error_of("x: " + std::string(5000, '[') + std::string(5000, ']')), "");
}

TEST(YamlLimits, AnAliasInsideItsOwnAnchorDoesNotLoopForever) {
  const std::string error = error_of("a: &a [1, *a]\n");
  // yaml-cpp refuses an unknown alias or builds a cycle: either way one ConfigError.
  EXPECT_NE(error, "");
}

TEST(YamlLimits, TooLargeATextIsRefusedBeforeParsing) {
  YamlLimits limits;
  limits.max_bytes = 100;
  EXPECT_THROW(check_yaml_size(std::string(101, '#'), "f.yaml", limits), ConfigError);
  EXPECT_NO_THROW(check_yaml_size(std::string(100, '#'), "f.yaml", limits));
}

TEST(TextFile, AFileThatNeverEndsIsRefused) {
  try {
    read_text_file("/dev/zero", "YAML file", 1 << 20);
    ADD_FAILURE() << "read /dev/zero to the end";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("/dev/zero: the YAML file is larger than 1 MiB"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(read_text_file("/nonexistent/x.yaml"), ConfigError);
  EXPECT_THROW(read_text_file("/tmp"), ConfigError);
}

TEST(YamlNumbers, NonFiniteNumbersAreRefusedWithFileLineAndField) {
  for (const std::string value : {".nan", ".NaN", ".inf", "-.inf", "+.Inf"}) {
    const YamlField root = YamlField::load_string("a:\n  b: " + value + "\n", "f.yaml");
    try {
      root.child("a").child("b").as<double>();
      ADD_FAILURE() << value << " was read as a number";
    } catch (const ConfigError& error) {
      const std::string text = error.what();
      EXPECT_NE(text.find("f.yaml:2:"), std::string::npos) << text;
      EXPECT_NE(text.find("a.b"), std::string::npos) << text;
      EXPECT_NE(text.find("finite number"), std::string::npos) << text;
    }
  }
  EXPECT_THROW(YamlField::load_string("v: 1e999\n", "f").child("v").as<double>(), ConfigError);
  const YamlField list = YamlField::load_string("v: [1, .nan]\n", "f.yaml");
  EXPECT_THROW(list.child("v").as<std::vector<double>>(), ConfigError);
  EXPECT_DOUBLE_EQ(YamlField::load_string("v: -1.5e3\n", "f").child("v").as<double>(), -1500);
}

}  // namespace
}  // namespace icosa::sim::config
