#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace eprosima::fastrtps::types {
class DynamicData;
}

namespace icosa::components::introspection {

// Converts a sample of any type (as Fast DDS dynamic data) to JSON, fields in
// declaration order: structs become objects, arrays and sequences lists,
// enums their enumerator's name.
nlohmann::ordered_json to_json(eprosima::fastrtps::types::DynamicData& data);

// Readable multi-line text in YAML style: short scalar lists and flat structs
// on one line, the rest indented.
std::string to_readable_text(const nlohmann::ordered_json& sample);

}  // namespace icosa::components::introspection
