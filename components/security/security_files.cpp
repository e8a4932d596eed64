#include "components/security/security_files.hpp"

#include <optional>
#include <tuple>
#include <utility>

#include "components/security/certificates.hpp"
#include "components/security/permissions_document.hpp"
#include "components/security/security_error.hpp"

namespace icosa::components::security {
namespace {

// The content of `document`, which must be signed by the permissions CA.
std::string verified_document(const std::filesystem::path& document,
                              const std::filesystem::path& ca_file, X509* ca) {
  std::optional<std::string> content = smime_verified_content(document, ca);
  if (!content) {
    throw SecurityError("security: " + document.string() + " is not signed by the permissions CA " +
                        ca_file.string());
  }
  return std::move(*content);
}

std::chrono::system_clock::time_point grant_time(const std::filesystem::path& document,
                                                 const char* element, const std::string& text) {
  const auto time = parse_xml_time(text);
  if (!time) {
    throw SecurityError("security: " + document.string() + ": <" + element + "> '" + text +
                        "' is not an XML dateTime (like 2024-05-01T12:00:00)");
  }
  return *time;
}

std::string utc_text(std::chrono::system_clock::time_point t) {
  return format_utc(t, "%Y-%m-%d %H:%M:%S UTC");
}

// Why `grant` is not valid `now` ("" when it is).
std::string validity_problem(const std::filesystem::path& document, const PermissionsGrant& grant,
                             std::chrono::system_clock::time_point now) {
  if (!grant.not_before.empty()) {
    const auto from = grant_time(document, "not_before", grant.not_before);
    if (now < from) return "only from " + utc_text(from) + " on: not valid yet";
  }
  if (!grant.not_after.empty()) {
    const auto until = grant_time(document, "not_after", grant.not_after);
    if (now > until) return "only until " + utc_text(until) + ": expired";
  }
  return "";
}

// Fast DDS uses the first grant whose subject is the identity certificate's and which is
// valid now.
void check_grant(const SecurityFiles& files, const std::string& permissions,
                 const std::string& subject, std::chrono::system_clock::time_point now) {
  std::string granted;
  std::string problem;
  for (const PermissionsGrant& grant : permissions_grants(permissions)) {
    granted += (granted.empty() ? "'" : ", '") + grant.subject_name + "'";
    if (!same_distinguished_name(grant.subject_name, subject)) continue;
    const std::string why = validity_problem(files.permissions, grant, now);
    if (why.empty()) return;
    if (problem.empty()) problem = why;
  }
  if (!problem.empty()) {
    throw SecurityError("security: " + files.permissions.string() + " grants '" + subject + "' " +
                        problem);
  }
  throw SecurityError("security: " + files.permissions.string() + " grants the subject " +
                      (granted.empty() ? std::string("(none)") : granted) + ", not '" + subject +
                      "' of the identity " + files.identity_certificate.string());
}

}  // namespace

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
  verified_document(files.governance, files.permissions_ca, permissions_ca.get());
  const std::string permissions =
      verified_document(files.permissions, files.permissions_ca, permissions_ca.get());
  check_grant(files, permissions, subject_name(certificate.get()), now);
}

}  // namespace icosa::components::security
