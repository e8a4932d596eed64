#include "components/viewer/foxglove_client_message.hpp"

#include <limits>

namespace icosa::components::viewer {
namespace {

constexpr std::size_t kMaxEntries = 4096;  // more subscriptions than channels is a bad client

// `value` as an unsigned 32-bit integer; `where` names it in the error.
std::uint32_t as_u32(const nlohmann::json& value, const std::string& where) {
  if (!value.is_number_unsigned() ||
      value.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max()) {
    throw ClientMessageError(where + ": expected an unsigned 32-bit integer, got " + value.dump());
  }
  return value.get<std::uint32_t>();
}

std::uint32_t u32_field(const nlohmann::json& object, const char* key, const std::string& where) {
  const auto found = object.find(key);
  if (found == object.end()) throw ClientMessageError(where + ": missing \"" + key + "\"");
  return as_u32(*found, where + "." + key);
}

const nlohmann::json& array_field(const nlohmann::json& op, const char* key) {
  const auto found = op.find(key);
  const std::string name = op["op"].get<std::string>();
  if (found == op.end() || !found->is_array()) {
    throw ClientMessageError(name + ": expected \"" + key + "\" to be an array");
  }
  if (found->size() > kMaxEntries) {
    throw ClientMessageError(name + ": more than " + std::to_string(kMaxEntries) + " entries");
  }
  return *found;
}

ClientMessage subscribe(const nlohmann::json& op) {
  ClientMessage parsed;
  parsed.kind = ClientMessage::Kind::subscribe;
  const auto& list = array_field(op, "subscriptions");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = "subscribe.subscriptions[" + std::to_string(i) + "]";
    if (!list[i].is_object()) throw ClientMessageError(where + ": expected an object");
    parsed.subscriptions.push_back(
        {u32_field(list[i], "id", where), u32_field(list[i], "channelId", where)});
  }
  return parsed;
}

ClientMessage unsubscribe(const nlohmann::json& op) {
  ClientMessage parsed;
  parsed.kind = ClientMessage::Kind::unsubscribe;
  const auto& list = array_field(op, "subscriptionIds");
  for (std::size_t i = 0; i < list.size(); ++i) {
    parsed.subscription_ids.push_back(
        as_u32(list[i], "unsubscribe.subscriptionIds[" + std::to_string(i) + "]"));
  }
  return parsed;
}

}  // namespace

ClientMessage parse_client_message(std::string_view text) {
  const nlohmann::json op = nlohmann::json::parse(text, nullptr, false);
  if (op.is_discarded()) throw ClientMessageError("not JSON");
  if (!op.is_object()) throw ClientMessageError("expected a JSON object");
  const auto name = op.find("op");
  if (name == op.end() || !name->is_string())
    throw ClientMessageError("expected \"op\" as a string");
  const std::string& op_name = name->get_ref<const std::string&>();
  if (op_name == "subscribe") return subscribe(op);
  if (op_name == "unsubscribe") return unsubscribe(op);
  if (op_name.rfind("icosa.", 0) == 0) return {ClientMessage::Kind::extension, {}, {}, op};
  throw ClientMessageError("unsupported op \"" + op_name + "\" (this server supports subscribe, " +
                           "unsubscribe and icosa.* ops)");
}

std::string status_message(StatusLevel level, const std::string& message) {
  return nlohmann::json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}
      .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace icosa::components::viewer
