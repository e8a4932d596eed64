#include "components/runtime/sample_source.hpp"

#include <fmt/format.h>

namespace icosa::components::runtime {

std::string SampleSource::to_string() const {
  std::string out;
  for (std::size_t i = 0; i < guid.size(); ++i) {
    out += fmt::format("{}{:02x}", i == 0 ? "" : (i == 12 ? "|" : "."), guid[i]);
  }
  return out;
}

}  // namespace icosa::components::runtime
