#include "components/security/certificates.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>

#include <cstdio>
#include <ctime>

#include "components/security/security_error.hpp"
#include "sim/config/atomic_file.hpp"

namespace icosa::components::security {
namespace {

struct BioDeleter {
  void operator()(BIO* bio) const { BIO_free_all(bio); }
};
using Bio = std::unique_ptr<BIO, BioDeleter>;

struct Pkcs7Deleter {
  void operator()(PKCS7* p7) const { PKCS7_free(p7); }
};

std::string openssl_error() {
  const unsigned long code = ERR_get_error();
  if (code == 0) return "unknown OpenSSL error";
  char text[256];
  ERR_error_string_n(code, text, sizeof(text));
  ERR_clear_error();
  return text;
}

[[noreturn]] void fail(const std::string& what) {
  throw SecurityError(what + ": " + openssl_error());
}

Bio open_file(const std::filesystem::path& file, const char* mode) {
  Bio bio(BIO_new_file(file.c_str(), mode));
  if (!bio) throw SecurityError("cannot open " + file.string());
  return bio;
}

std::string read_bio(BIO* bio) {
  std::string text;
  char buffer[4096];
  for (int n; (n = BIO_read(bio, buffer, sizeof(buffer))) > 0;) text.append(buffer, n);
  return text;
}

void add_extension(X509* certificate, X509* issuer, int nid, const char* value) {
  X509V3_CTX context;
  X509V3_set_ctx(&context, issuer != nullptr ? issuer : certificate, certificate, nullptr, nullptr,
                 0);
  X509_EXTENSION* extension = X509V3_EXT_conf_nid(nullptr, &context, nid, value);
  if (extension == nullptr) fail("cannot make a certificate extension");
  X509_add_ext(certificate, extension, -1);
  X509_EXTENSION_free(extension);
}

}  // namespace

void KeyDeleter::operator()(EVP_PKEY* key) const { EVP_PKEY_free(key); }
void CertificateDeleter::operator()(X509* certificate) const { X509_free(certificate); }

Key generate_key() {
  Key key(EVP_EC_gen("P-256"));
  if (!key) fail("cannot generate an EC key");
  return key;
}

Certificate make_certificate(const std::string& common_name, EVP_PKEY* key, X509* issuer,
                             EVP_PKEY* issuer_key, bool is_ca, TimePoint not_before,
                             TimePoint not_after, long serial) {
  Certificate certificate(X509_new());
  X509* x = certificate.get();
  X509_set_version(x, 2);
  ASN1_INTEGER_set(X509_get_serialNumber(x), serial);
  ASN1_TIME_set(X509_getm_notBefore(x), std::chrono::system_clock::to_time_t(not_before));
  ASN1_TIME_set(X509_getm_notAfter(x), std::chrono::system_clock::to_time_t(not_after));
  X509_set_pubkey(x, key);
  X509_NAME* name = X509_get_subject_name(x);
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC,
                             reinterpret_cast<const unsigned char*>(common_name.c_str()), -1, -1,
                             0);
  X509_set_issuer_name(x, issuer != nullptr ? X509_get_subject_name(issuer) : name);
  add_extension(x, issuer, NID_basic_constraints, is_ca ? "critical,CA:TRUE" : "CA:FALSE");
  add_extension(x, issuer, NID_key_usage,
                is_ca ? "critical,digitalSignature,keyCertSign,cRLSign"
                      : "critical,digitalSignature,keyAgreement");
  add_extension(x, issuer, NID_subject_key_identifier, "hash");
  if (X509_sign(x, issuer_key != nullptr ? issuer_key : key, EVP_sha256()) == 0) {
    fail("cannot sign the certificate of " + common_name);
  }
  return certificate;
}

// PEM text in memory, then one atomic write: `security init --force` never leaves a key or a
// certificate half written, and a key is created 0600 (a private key is for its owner only).
void write_key(const std::filesystem::path& file, EVP_PKEY* key) {
  Bio pem(BIO_new(BIO_s_mem()));
  if (PEM_write_bio_PrivateKey(pem.get(), key, nullptr, nullptr, 0, nullptr, nullptr) == 0) {
    fail("cannot write " + file.string());
  }
  sim::config::write_file_atomically(file, read_bio(pem.get()), 0600);
}

void write_certificate(const std::filesystem::path& file, X509* certificate) {
  Bio pem(BIO_new(BIO_s_mem()));
  if (PEM_write_bio_X509(pem.get(), certificate) == 0) fail("cannot write " + file.string());
  sim::config::write_file_atomically(file, read_bio(pem.get()));
}

Key read_key(const std::filesystem::path& file) {
  Bio bio = open_file(file, "r");
  Key key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
  if (!key) throw SecurityError(file.string() + " is not a PEM private key");
  return key;
}

Certificate read_certificate(const std::filesystem::path& file) {
  Bio bio = open_file(file, "r");
  Certificate certificate(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!certificate) {
    ERR_clear_error();
    throw SecurityError(file.string() + " is not a PEM certificate (corrupt?)");
  }
  return certificate;
}

std::string smime_sign(const std::string& text, X509* signer, EVP_PKEY* signer_key) {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Bio in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  std::unique_ptr<PKCS7, Pkcs7Deleter> p7(PKCS7_sign(signer, signer_key, nullptr, in.get(), flags));
  if (!p7) fail("cannot sign");
  Bio out(BIO_new(BIO_s_mem()));
  if (SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags) == 0) fail("cannot write S/MIME");
  return read_bio(out.get());
}

std::optional<std::string> smime_verified_content(const std::filesystem::path& smime_file,
                                                  X509* ca) {
  Bio in = open_file(smime_file, "r");
  BIO* content = nullptr;
  std::unique_ptr<PKCS7, Pkcs7Deleter> p7(SMIME_read_PKCS7(in.get(), &content));
  Bio content_owner(content);
  if (!p7) {
    ERR_clear_error();
    return std::nullopt;
  }
  X509_STORE* store = X509_STORE_new();
  X509_STORE_add_cert(store, ca);
  Bio out(BIO_new(BIO_s_mem()));
  const int ok = PKCS7_verify(p7.get(), nullptr, store, content, out.get(), PKCS7_TEXT);
  X509_STORE_free(store);
  ERR_clear_error();
  if (ok != 1) return std::nullopt;
  return read_bio(out.get());
}

std::string certificate_problem(X509* certificate, X509* issuer, TimePoint now) {
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  if (X509_cmp_time(X509_get0_notBefore(certificate), const_cast<std::time_t*>(&t)) > 0) {
    return "is not valid yet";
  }
  if (X509_cmp_time(X509_get0_notAfter(certificate), const_cast<std::time_t*>(&t)) < 0) {
    return "expired on " + not_after_text(certificate);
  }
  if (issuer != nullptr && X509_verify(certificate, X509_get0_pubkey(issuer)) != 1) {
    ERR_clear_error();
    return "is not signed by the identity CA";
  }
  return "";
}

bool key_matches(X509* certificate, EVP_PKEY* key) {
  const bool ok = X509_check_private_key(certificate, key) == 1;
  ERR_clear_error();
  return ok;
}

std::string not_after_text(X509* certificate) {
  Bio out(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(out.get(), X509_get0_notAfter(certificate));
  return read_bio(out.get());
}

std::string subject_name(X509* certificate) {
  Bio out(BIO_new(BIO_s_mem()));
  // Fast DDS's PKI-DH prints subjects so (UTF-8 kept as it is, not escaped).
  X509_NAME_print_ex(out.get(), X509_get_subject_name(certificate), 0,
                     XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB);
  return read_bio(out.get());
}

}  // namespace icosa::components::security
