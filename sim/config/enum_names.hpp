#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/config/name_list.hpp"

// The names of an enum's values, written once as a table: name_of() for printing, parse() for
// reading a user's text. Replaces the switch-to-string and if-chain-parse pairs that had to be
// kept in step by hand.
namespace icosa::sim::config {

template <class Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

// How parse() lists the accepted names after "unknown <what> '<text>'": the default gives
// " (a, b, c)"; {": use ", ", ", " or ", ""} gives ": use a, b or c".
struct NameListStyle {
  std::string_view before = " (";
  std::string_view separator = ", ";
  std::string_view last_separator = ", ";
  std::string_view after = ")";
};

template <class Enum, std::size_t N>
class EnumNames {
 public:
  // `what` names the kind of value in parse()'s message ("planner", "POI layout").
  constexpr EnumNames(std::string_view what, const EnumName<Enum> (&names)[N],
                      NameListStyle style = {})
      : what_(what), style_(style) {
    for (std::size_t i = 0; i < N; ++i) names_[i] = names[i];
  }

  // The value's name, or `fallback` for a value the table lacks (a cast out of range).
  constexpr std::string_view name_of(Enum value, std::string_view fallback = "?") const {
    for (const auto& entry : names_) {
      if (entry.value == value) return entry.name;
    }
    return fallback;
  }

  constexpr std::optional<Enum> find(std::string_view name) const {
    for (const auto& entry : names_) {
      if (entry.name == name) return entry.value;
    }
    return std::nullopt;
  }

  // The value named `name`; std::invalid_argument "unknown <what> '<name>'" and the accepted
  // names (in the table's order, in the table's style) otherwise.
  Enum parse(std::string_view name) const {
    if (const auto value = find(name)) return *value;
    throw std::invalid_argument("unknown " + std::string(what_) + " '" + std::string(name) + "'" +
                                std::string(style_.before) + names() + std::string(style_.after));
  }

  // The accepted names joined in the table's style, e.g. "G, L or D".
  std::string names() const {
    std::array<std::string_view, N> list;
    for (std::size_t i = 0; i < N; ++i) list[i] = names_[i].name;
    return join_names(list, style_.separator, style_.last_separator);
  }

  constexpr const std::array<EnumName<Enum>, N>& entries() const { return names_; }

 private:
  std::string_view what_;
  NameListStyle style_;
  std::array<EnumName<Enum>, N> names_{};
};

}  // namespace icosa::sim::config
