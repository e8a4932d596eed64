# DDS Security files: certificates, governance and permissions, signed with OpenSSL's
# libcrypto (`icosa security init`), and their checks before a participant starts. No DDS.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
icosa_add_library(icosa_components_security
  SOURCES certificates.cpp permissions_document.cpp security_files.cpp security_init.cpp
  PRIVATE icosa::sim_config OpenSSL::Crypto nlohmann_json::nlohmann_json)
