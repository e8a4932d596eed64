#pragma once

// The figures docs/results.md states for a shipped artefact (a policy, a mission), pinned:
// a test measures the artefact now, writes each figure as the doc writes it, and fails
// unless the doc states exactly that. A change that moves a figure fails until the figure,
// the doc and the closing note are updated together.

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/support/test_support.hpp"

namespace icosa::cli_testing {

class ResultsDoc {
 public:
  ResultsDoc()
      : text_(
            folded(icosa::testing::read_text(std::string(ICOSA_SOURCE_DIR) + "/docs/results.md"))) {
  }

  // Whether the doc states `figure` word for word (line breaks and runs of blanks count as
  // one blank, in both).
  bool states(const std::string& figure) const {
    return text_.find(folded(figure)) != std::string::npos;
  }

  // Fails the test (and goes on) unless the doc states `figure`.
  void expect_states(const std::string& figure) const {
    EXPECT_TRUE(states(figure))
        << "docs/results.md does not state \"" << figure
        << "\", which the shipped artefact gives now: update the figure in the doc, its test "
           "and the closing note together";
  }

 private:
  static std::string folded(const std::string& text) {
    std::string out;
    for (const char c : text) {
      const bool blank = c == ' ' || c == '\n' || c == '\t' || c == '\r';
      if (!blank) {
        out.push_back(c);
      } else if (!out.empty() && out.back() != ' ') {
        out.push_back(' ');
      }
    }
    return out;
  }

  std::string text_;
};

// `value` with `digits` decimals, as the doc writes it.
inline std::string fixed(double value, int digits) { return fmt::format("{:.{}f}", value, digits); }

}  // namespace icosa::cli_testing
