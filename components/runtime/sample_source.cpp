#include "components/runtime/sample_source.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>

#include <fmt/format.h>

namespace icosa::runtime {

std::string SampleSource::to_string() const {
  std::string out;
  for (std::size_t i = 0; i < guid.size(); ++i) {
    out += fmt::format("{}{:02x}", i == 0 ? "" : (i == 12 ? "|" : "."), guid[i]);
  }
  return out;
}

SampleSource source_of(const eprosima::fastdds::dds::DataWriter& writer) {
  const auto& g = writer.guid();
  SampleSource source;
  for (std::size_t i = 0; i < 12; ++i) source.guid[i] = g.guidPrefix.value[i];
  for (std::size_t i = 0; i < 4; ++i) source.guid[12 + i] = g.entityId.value[i];
  return source;
}

}  // namespace icosa::runtime
