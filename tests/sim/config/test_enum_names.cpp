#include "sim/config/enum_names.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "sim/config/name_list.hpp"

namespace icosa::sim::config {
namespace {

enum class Colour { red, green, blue };

constexpr EnumNames<Colour, 3> kColours{
    "colour", {{Colour::red, "red"}, {Colour::green, "green"}, {Colour::blue, "blue"}}};

std::string parse_error(const auto& names, std::string_view text) {
  try {
    names.parse(text);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "no error";
}

TEST(EnumNames, NamesEveryValueAtCompileTime) {
  static_assert(kColours.name_of(Colour::green) == "green");
  static_assert(kColours.find("blue") == Colour::blue);
  static_assert(!kColours.find("purple"));
  EXPECT_EQ(kColours.name_of(Colour::red), "red");
}

TEST(EnumNames, AValueOutsideTheTableGetsTheFallback) {
  EXPECT_EQ(kColours.name_of(static_cast<Colour>(7)), "?");
  EXPECT_EQ(kColours.name_of(static_cast<Colour>(7), "unknown"), "unknown");
}

TEST(EnumNames, ParseReadsEveryName) {
  for (const auto& entry : kColours.entries()) EXPECT_EQ(kColours.parse(entry.name), entry.value);
}

TEST(EnumNames, ParseListsTheAcceptedNamesInTheDefaultStyle) {
  EXPECT_EQ(parse_error(kColours, "purple"), "unknown colour 'purple' (red, green, blue)");
  EXPECT_EQ(parse_error(kColours, ""), "unknown colour '' (red, green, blue)");
}

TEST(EnumNames, ParseListsTheAcceptedNamesInTheTablesStyle) {
  constexpr EnumNames<Colour, 3> use_style{
      "colour",
      {{Colour::red, "R"}, {Colour::green, "G"}, {Colour::blue, "B"}},
      {": use ", ", ", " or ", ""}};
  EXPECT_EQ(parse_error(use_style, "X"), "unknown colour 'X': use R, G or B");
  constexpr EnumNames<Colour, 2> bars{
      "colour", {{Colour::red, "r"}, {Colour::blue, "b"}}, {" (", " | ", " | ", ")"}};
  EXPECT_EQ(parse_error(bars, "g"), "unknown colour 'g' (r | b)");
  EXPECT_EQ(bars.names(), "r | b");
}

TEST(EnumNames, OneNameNeedsNoSeparator) {
  constexpr EnumNames<Colour, 1> one{"colour", {{Colour::red, "red"}}};
  EXPECT_EQ(one.names(), "red");
}

TEST(JoinNames, JoinsTheLastTwoWithTheirOwnSeparator) {
  EXPECT_EQ(join_names(std::vector<std::string>{}), "");
  EXPECT_EQ(join_names(std::vector<std::string>{"a"}, ", ", " or "), "a");
  EXPECT_EQ(join_names(std::vector<std::string>{"a", "b"}, ", ", " or "), "a or b");
  EXPECT_EQ(join_names(std::vector<std::string>{"a", "b", "c"}, ", ", " or "), "a, b or c");
  EXPECT_EQ(join_names(std::vector<std::string>{"a", "b", "c"}), "a, b, c");
}

}  // namespace
}  // namespace icosa::sim::config
