#include "components/security/security_init.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "components/security/certificates.hpp"
#include "components/security/permissions_document.hpp"
#include "components/security/security_error.hpp"
#include "components/security/security_files.hpp"
#include "sim/config/atomic_file.hpp"

namespace icosa::components::security {
namespace {

// Every domain id icosa uses (see kMaxDomainId in components/runtime/participant.hpp).
constexpr const char* kDomains =
    "<domains><id_range><min>0</min><max>232</max></id_range></domains>";

std::string xml_time(std::chrono::system_clock::time_point t) {
  return format_utc(t, "%Y-%m-%dT%H:%M:%S");
}

void check_name(const std::string& name) {
  const bool plain =
      !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
      });
  if (!plain) {
    throw SecurityError("security: participant name '" + name +
                        "' must be 1-64 letters, digits, '_' or '-'");
  }
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  try {
    sim::config::write_file_atomically(file, text);
  } catch (const std::runtime_error& error) {
    throw SecurityError("security: " + std::string(error.what()));
  }
}

std::string topic_list(const std::vector<std::string>& topics) {
  std::string xml;
  for (const auto& topic : topics) xml += "<topic>" + topic + "</topic>";
  return xml;
}

std::string partition_list(const std::vector<std::string>& patterns) {
  std::string xml;
  for (const auto& pattern : patterns) xml += "<partition>" + pattern + "</partition>";
  return xml;
}

// Names, commanders, validity and an existing set: every mistake before a file is written.
void check_options(const SecurityInitOptions& options) {
  if (options.participants.empty()) {
    throw SecurityError("security: name at least one participant");
  }
  std::set<std::string> names;
  for (const auto& name : options.participants) {
    check_name(name);
    if (!names.insert(name).second) {
      throw SecurityError("security: participant '" + name + "' is named twice");
    }
  }
  for (const auto& name : options.commanders) {
    if (names.count(name) == 0) {
      throw SecurityError("security: commander '" + name + "' is not one of the participants");
    }
  }
  if (!(options.valid_until > options.valid_from)) {
    throw SecurityError("security: the validity ends before it starts");
  }
  check_name(options.real_robot_partition);
  if (std::filesystem::exists(options.dir / "identity_ca.pem") && !options.overwrite) {
    throw SecurityError("security: " + options.dir.string() +
                        " already holds a security set (--force replaces it)");
  }
}

// A certificate authority: its key and self-signed certificate.
struct Authority {
  Key key;
  Certificate certificate;
};

Authority make_authority(const std::string& name, const SecurityInitOptions& options,
                         long& serial) {
  Key key = generate_key();
  Certificate certificate = make_certificate(name, key.get(), nullptr, nullptr, true,
                                             options.valid_from, options.valid_until, serial++);
  return Authority{std::move(key), std::move(certificate)};
}

// One participant's identity (signed by the identity CA) and grant (signed by the permissions
// CA); its entry of security.json.
nlohmann::ordered_json write_participant(const std::string& name,
                                         const SecurityInitOptions& options,
                                         const Authority& identity_ca,
                                         const Authority& permissions_ca, long& serial) {
  const bool commander = std::find(options.commanders.begin(), options.commanders.end(), name) !=
                         options.commanders.end();
  const Key key = generate_key();
  const Certificate certificate =
      make_certificate(name, key.get(), identity_ca.certificate.get(), identity_ca.key.get(), false,
                       options.valid_from, options.valid_until, serial++);
  const SecurityFiles files = security_files(options.dir, name);
  write_certificate(files.identity_certificate, certificate.get());
  write_key(files.private_key, key.get());
  const std::string grant = permissions_xml(name, commander, options.real_robot_partition,
                                            options.valid_from, options.valid_until);
  write_text(options.dir / "permissions" / (name + ".xml"), grant);
  write_text(files.permissions,
             smime_sign(grant, permissions_ca.certificate.get(), permissions_ca.key.get()));
  return {{"name", name}, {"subject", "CN=" + name}, {"commander", commander}};
}

}  // namespace

std::vector<std::string> all_partitions_but(const std::string& name) {
  // Names are letters, digits, '_' and '-' (check_name): none is special in a pattern.
  std::vector<std::string> patterns;
  for (std::size_t i = 0; i < name.size(); ++i) {
    patterns.push_back(name.substr(0, i));                                    // a proper prefix
    patterns.push_back(name.substr(0, i) + "[!" + name.substr(i, 1) + "]*");  // differs at i
  }
  patterns.push_back(name + "?*");  // longer
  return patterns;
}

const std::vector<std::string>& commanded_topics() {
  static const std::vector<std::string> topics{"muscle_command", "goal"};
  return topics;
}

std::string governance_xml() {
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      )") +
         kDomains + R"(
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string permissions_xml(const std::string& participant, bool commander,
                            const std::string& real_robot_partition,
                            std::chrono::system_clock::time_point valid_from,
                            std::chrono::system_clock::time_point valid_until) {
  // Fast DDS decides by the first rule whose topics match, and checks partitions only in
  // allow rules (a deny rule would deny the topic in every partition). So a participant that
  // is not a commander gets, first, an allow rule for the commanded topics in every partition
  // *but* the real robots': the complement of one name, spelled as partition patterns.
  std::string restricted;
  if (!commander) {
    restricted = std::string("      <allow_rule>\n        ") + kDomains +
                 "\n        <publish><topics>" + topic_list(commanded_topics()) +
                 "</topics><partitions>" +
                 partition_list(all_partitions_but(real_robot_partition)) +
                 "</partitions></publish>\n      </allow_rule>\n";
  }
  const std::string everything =
      "<topics><topic>*</topic></topics><partitions><partition>*</partition></partitions>";
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")") +
         participant + R"(">
      <subject_name>CN=)" +
         participant + R"(</subject_name>
      <validity><not_before>)" +
         xml_time(valid_from) + "</not_before><not_after>" + xml_time(valid_until) +
         R"(</not_after></validity>
)" + restricted +
         "      <allow_rule>\n        " + kDomains + "\n        <publish>" + everything +
         "</publish>\n        <subscribe>" + everything + R"(</subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

void init_security(const SecurityInitOptions& options) {
  check_options(options);
  const std::filesystem::path& dir = options.dir;
  for (const char* sub : {"", "ca", "identities", "permissions"}) {
    std::filesystem::create_directories(dir / sub);
  }
  long serial = 1;
  const Authority identity_ca = make_authority("icosa identity CA", options, serial);
  const Authority permissions_ca = make_authority("icosa permissions CA", options, serial);
  write_certificate(dir / "identity_ca.pem", identity_ca.certificate.get());
  write_key(dir / "ca" / "identity_ca.key", identity_ca.key.get());
  write_certificate(dir / "permissions_ca.pem", permissions_ca.certificate.get());
  write_key(dir / "ca" / "permissions_ca.key", permissions_ca.key.get());

  const std::string governance = governance_xml();
  write_text(dir / "governance.xml", governance);
  write_text(dir / "governance.p7s",
             smime_sign(governance, permissions_ca.certificate.get(), permissions_ca.key.get()));

  nlohmann::ordered_json summary{{"valid_from", xml_time(options.valid_from) + "Z"},
                                 {"valid_until", xml_time(options.valid_until) + "Z"},
                                 {"real_robot_partition", options.real_robot_partition},
                                 {"commanded_topics", commanded_topics()},
                                 {"participants", nlohmann::ordered_json::array()}};
  for (const auto& name : options.participants) {
    summary["participants"].push_back(
        write_participant(name, options, identity_ca, permissions_ca, serial));
  }
  write_text(dir / "security.json", summary.dump(2) + "\n");
}

}  // namespace icosa::components::security
