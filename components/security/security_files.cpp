#include "components/security/security_files.hpp"

#include "components/security/certificates.hpp"
#include "components/security/security_error.hpp"

namespace icosa::security {

SecurityFiles security_files(const std::filesystem::path& dir, const std::string& identity) {
  const std::filesystem::path root = std::filesystem::absolute(dir).lexically_normal();
  return SecurityFiles{root / "identity_ca.pem",
                       root / "identities" / (identity + ".pem"),
                       root / "identities" / (identity + ".key"),
                       root / "permissions_ca.pem",
                       root / "governance.p7s",
                       root / "permissions" / (identity + ".p7s")};
}

void check_security_files(const std::filesystem::path& dir, const std::string& identity) {
  const SecurityFiles files = security_files(dir, identity);
  for (const auto& file : {files.identity_ca, files.identity_certificate, files.private_key,
                           files.permissions_ca, files.governance, files.permissions}) {
    if (!std::filesystem::is_regular_file(file)) {
      throw SecurityError("security: no file " + file.string() + " (is '" + identity +
                          "' one of the participants `icosa security init` named?)");
    }
  }
  const auto now = std::chrono::system_clock::now();
  const Certificate identity_ca = read_certificate(files.identity_ca);
  const Certificate permissions_ca = read_certificate(files.permissions_ca);
  const Certificate certificate = read_certificate(files.identity_certificate);
  for (const auto& [file, cert, issuer] :
       {std::tuple{files.identity_ca, identity_ca.get(), static_cast<X509*>(nullptr)},
        std::tuple{files.permissions_ca, permissions_ca.get(), static_cast<X509*>(nullptr)},
        std::tuple{files.identity_certificate, certificate.get(), identity_ca.get()}}) {
    if (const std::string problem = certificate_problem(cert, issuer, now); !problem.empty()) {
      throw SecurityError("security: certificate " + file.string() + " " + problem);
    }
  }
  const Key key = read_key(files.private_key);
  if (!key_matches(certificate.get(), key.get())) {
    throw SecurityError("security: " + files.private_key.string() + " is not the key of " +
                        files.identity_certificate.string());
  }
  for (const auto& document : {files.governance, files.permissions}) {
    if (!smime_verifies(document, permissions_ca.get())) {
      throw SecurityError("security: " + document.string() +
                          " is not signed by the permissions CA " + files.permissions_ca.string());
    }
  }
}

}  // namespace icosa::security
