#pragma once

#include <cstddef>
#include <iterator>
#include <string>
#include <string_view>

namespace icosa::sim::config {

// Names joined for a message: "a, b, c" or, with last_separator " or ", "a, b or c".
template <class Names>
std::string join_names(const Names& names, std::string_view separator = ", ",
                       std::string_view last_separator = ", ") {
  std::string text;
  const std::size_t count = std::size(names);
  std::size_t i = 0;
  for (const auto& name : names) {
    if (i > 0) text += i + 1 == count ? last_separator : separator;
    text += name;
    ++i;
  }
  return text;
}

}  // namespace icosa::sim::config
