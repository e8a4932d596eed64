#include "components/runtime/security_properties.hpp"

namespace icosa::components::runtime {

std::vector<std::pair<std::string, std::string>> security_properties(
    const security::SecurityFiles& files) {
  const auto uri = [](const std::filesystem::path& file) { return "file://" + file.string(); };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
          {auth + "identity_ca", uri(files.identity_ca)},
          {auth + "identity_certificate", uri(files.identity_certificate)},
          {auth + "private_key", uri(files.private_key)},
          {"dds.sec.access.plugin", "builtin.Access-Permissions"},
          {access + "permissions_ca", uri(files.permissions_ca)},
          {access + "governance", uri(files.governance)},
          {access + "permissions", uri(files.permissions)},
          {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
}

}  // namespace icosa::components::runtime
