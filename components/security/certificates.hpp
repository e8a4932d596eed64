#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

// X.509 identities and S/MIME signatures for DDS Security, on OpenSSL's libcrypto. Only
// what `icosa security init` writes and what a participant checks before it starts.

typedef struct evp_pkey_st EVP_PKEY;
typedef struct x509_st X509;

namespace icosa::components::security {

using TimePoint = std::chrono::system_clock::time_point;

struct KeyDeleter {
  void operator()(EVP_PKEY* key) const;
};
struct CertificateDeleter {
  void operator()(X509* certificate) const;
};
using Key = std::unique_ptr<EVP_PKEY, KeyDeleter>;
using Certificate = std::unique_ptr<X509, CertificateDeleter>;

// A fresh ECDSA P-256 key (what Fast DDS's PKI-DH accepts beside RSA-2048).
Key generate_key();

// A certificate for `common_name` ("CN=<name>") valid over [not_before, not_after], signed by
// `issuer` (null: self-signed with `key`). A CA certificate may sign others.
Certificate make_certificate(const std::string& common_name, EVP_PKEY* key, X509* issuer,
                             EVP_PKEY* issuer_key, bool is_ca, TimePoint not_before,
                             TimePoint not_after, long serial);

void write_key(const std::filesystem::path& file, EVP_PKEY* key);  // mode 0600
void write_certificate(const std::filesystem::path& file, X509* certificate);
// Throws SecurityError naming the file when it does not hold a PEM key / certificate.
Key read_key(const std::filesystem::path& file);
Certificate read_certificate(const std::filesystem::path& file);

// The clear-signed S/MIME message of `text` (as `openssl smime -sign -text` writes it), the
// form Fast DDS reads governance and permissions documents in.
std::string smime_sign(const std::string& text, X509* signer, EVP_PKEY* signer_key);
// The signed content of `smime_file` (its text/plain MIME header removed, lines ending in
// CRLF as S/MIME signs text) when it is a valid signature by `ca`; nullopt when it is not (or
// not S/MIME at all).
std::optional<std::string> smime_verified_content(const std::filesystem::path& smime_file,
                                                  X509* ca);

// Problems found checking a certificate, in words; empty when it is fine.
std::string certificate_problem(X509* certificate, X509* issuer, TimePoint now);
bool key_matches(X509* certificate, EVP_PKEY* key);
std::string not_after_text(X509* certificate);
// The certificate's subject as Fast DDS reads it, in RFC 2253 text ("CN=robot1").
std::string subject_name(X509* certificate);

}  // namespace icosa::components::security
