#pragma once

// What a Publisher points to: one DataWriter, owned by its component (runtime side only).

#include <fastdds/dds/publisher/DataWriter.hpp>

#include "components/runtime/publisher.hpp"

namespace icosa::components::runtime {

class WriterHandle {
 public:
  explicit WriterHandle(eprosima::fastdds::dds::DataWriter* writer) : writer_(writer) {}
  eprosima::fastdds::dds::DataWriter* native() const { return writer_; }

 private:
  eprosima::fastdds::dds::DataWriter* writer_;
};

// The GUID of a writer, as subscribers see it in SampleSource.
SampleSource source_of(const eprosima::fastdds::dds::DataWriter& writer);

}  // namespace icosa::components::runtime
