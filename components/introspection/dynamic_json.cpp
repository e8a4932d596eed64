#include "components/introspection/dynamic_json.hpp"

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>

namespace icosa::components::introspection {
namespace types = eprosima::fastrtps::types;
using Json = nlohmann::ordered_json;

namespace {

Json struct_to_json(types::DynamicData& data);

// The value of member/item `id` of `data`, whose type is `type`.
Json value_to_json(types::DynamicData& data, types::MemberId id,
                   const types::DynamicType_ptr& type) {
  switch (type->get_kind()) {
    case types::TK_BOOLEAN:
      return data.get_bool_value(id);
    case types::TK_BYTE:
      return data.get_byte_value(id);
    case types::TK_INT16:
      return data.get_int16_value(id);
    case types::TK_INT32:
      return data.get_int32_value(id);
    case types::TK_INT64:
      return data.get_int64_value(id);
    case types::TK_UINT16:
      return data.get_uint16_value(id);
    case types::TK_UINT32:
      return data.get_uint32_value(id);
    case types::TK_UINT64:
      return data.get_uint64_value(id);
    case types::TK_FLOAT32:
      return data.get_float32_value(id);
    case types::TK_FLOAT64:
      return data.get_float64_value(id);
    case types::TK_FLOAT128:
      return static_cast<double>(data.get_float128_value(id));
    case types::TK_CHAR8:
      return std::string(1, data.get_char8_value(id));
    case types::TK_STRING8:
      return data.get_string_value(id);
    case types::TK_ENUM:
      return data.get_enum_value(id);
    case types::TK_STRUCTURE: {
      types::DynamicData* member = data.loan_value(id);
      Json out = struct_to_json(*member);
      data.return_loaned_value(member);
      return out;
    }
    case types::TK_ARRAY:
    case types::TK_SEQUENCE: {
      types::DynamicData* items = data.loan_value(id);
      const types::DynamicType_ptr element = type->get_descriptor()->get_element_type();
      const uint32_t count =
          type->get_kind() == types::TK_ARRAY ? type->get_total_bounds() : items->get_item_count();
      Json out = Json::array();
      for (uint32_t i = 0; i < count; ++i) out.push_back(value_to_json(*items, i, element));
      data.return_loaned_value(items);
      return out;
    }
    default:
      return "<unsupported type kind " + std::to_string(type->get_kind()) + ">";
  }
}

Json struct_to_json(types::DynamicData& data) {
  Json out = Json::object();
  types::MemberDescriptor member;
  for (uint32_t i = 0; i < data.get_item_count(); ++i) {
    const types::MemberId id = data.get_member_id_at_index(i);
    data.get_descriptor(member, id);
    out[member.get_name()] = value_to_json(data, id, member.get_type());
  }
  return out;
}

bool is_flat(const Json& value) {
  if (!value.is_structured()) return true;
  for (const auto& item : value) {
    if (item.is_structured()) return false;
  }
  return true;
}

// One line: {x: 1, y: 2} or [1, 2, 3].
std::string inline_text(const Json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (!value.is_structured()) return value.dump();
  std::string text = value.is_array() ? "[" : "{";
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (!first) text += ", ";
    first = false;
    if (value.is_object()) text += it.key() + ": ";
    text += inline_text(*it);
  }
  return text + (value.is_array() ? "]" : "}");
}

void append_text(const Json& value, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (is_flat(*it)) {
        out += pad + it.key() + ": " + inline_text(*it) + "\n";
      } else {
        out += pad + it.key() + ":\n";
        append_text(*it, indent + 2, out);
      }
    }
  } else if (value.is_array()) {
    for (const auto& item : value) {
      if (is_flat(item)) {
        out += pad + "- " + inline_text(item) + "\n";
      } else {
        out += pad + "-\n";
        append_text(item, indent + 2, out);
      }
    }
  } else {
    out += pad + inline_text(value) + "\n";
  }
}

}  // namespace

Json to_json(types::DynamicData& data) { return struct_to_json(data); }

std::string to_readable_text(const Json& sample) {
  std::string out;
  append_text(sample, 0, out);
  return out;
}

}  // namespace icosa::components::introspection
