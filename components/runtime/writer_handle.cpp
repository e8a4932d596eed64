#include "components/runtime/writer_handle.hpp"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

namespace icosa::components::runtime {

SampleSource source_of(const eprosima::fastdds::dds::DataWriter& writer) {
  const auto& g = writer.guid();
  SampleSource source;
  for (std::size_t i = 0; i < 12; ++i) source.guid[i] = g.guidPrefix.value[i];
  for (std::size_t i = 0; i < 4; ++i) source.guid[12 + i] = g.entityId.value[i];
  return source;
}

namespace detail {

bool write_sample(WriterHandle& writer, const void* sample) {
  // Fast DDS takes a non-const pointer but only reads (serializes) the sample.
  return writer.native()->write(const_cast<void*>(sample));
}

int matched_readers(WriterHandle& writer) {
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  writer.native()->get_publication_matched_status(status);
  return status.current_count;
}

SampleSource writer_source(WriterHandle& writer) { return source_of(*writer.native()); }

}  // namespace detail
}  // namespace icosa::components::runtime
