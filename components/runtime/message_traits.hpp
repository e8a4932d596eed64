#pragma once

// Binds each generated topic type to its fastddsgen support classes, so the typed publisher
// and subscription templates can find them from the type alone. One specialization per line
// of the topic table.

#include <string_view>

#include "components/runtime/topic_table.hpp"
#include "icosa/msg/all_support.h"
#include "icosa/msg/all_types.h"

namespace icosa::components::runtime {

template <class Message>
struct MessageTraits;  // Specialised below for every topic type.

#define ICOSA_MESSAGE_TRAITS(topic, Type, idl_file, key, qos, rate, what)               \
  template <>                                                                           \
  struct MessageTraits<::icosa::msg::Type> {                                            \
    using PubSubType = ::icosa::msg::Type##PubSubType;                                  \
    static constexpr bool has_robot_id = std::string_view(key).starts_with("robot_id"); \
    /* Registers the XTypes type object (needed by content filters). */                 \
    static void register_type_object() { register##idl_file##Types(); }                 \
  };
ICOSA_TOPIC_TABLE(ICOSA_MESSAGE_TRAITS)
#undef ICOSA_MESSAGE_TRAITS

}  // namespace icosa::components::runtime
