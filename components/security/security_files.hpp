#pragma once

#include <filesystem>
#include <string>

namespace icosa::components::security {

// The files of one participant identity in a directory `icosa security init` wrote:
//   identity_ca.pem, permissions_ca.pem, governance.p7s      shared by every participant
//   identities/<name>.pem, identities/<name>.key             the participant's identity
//   permissions/<name>.p7s                                   what it may publish/subscribe
//   ca/*.key                                                 the CAs' keys: keep them apart
struct SecurityFiles {
  std::filesystem::path identity_ca;
  std::filesystem::path identity_certificate;
  std::filesystem::path private_key;
  std::filesystem::path permissions_ca;
  std::filesystem::path governance;
  std::filesystem::path permissions;
};

SecurityFiles security_files(const std::filesystem::path& dir, const std::string& identity);

// Checks `identity`'s files before a participant uses them: present, readable, within their
// validity, signed by their CAs, key matching certificate, and permissions whose grant is for
// the identity certificate's subject (not another participant's) and valid now. Throws
// SecurityError with one line naming the file (Fast DDS itself would only refuse to create
// the participant).
void check_security_files(const std::filesystem::path& dir, const std::string& identity);

}  // namespace icosa::components::security
