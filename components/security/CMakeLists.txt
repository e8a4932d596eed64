# DDS Security files: certificates, governance and permissions, signed with OpenSSL's
# libcrypto (`icosa security init`), and their checks before a participant starts. No DDS.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(icosa_security certificates.cpp permissions_document.cpp security_files.cpp
                           security_init.cpp)
add_library(icosa::security ALIAS icosa_security)
target_include_directories(icosa_security PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(icosa_security PRIVATE icosa::config OpenSSL::Crypto nlohmann_json::nlohmann_json)
icosa_strict(icosa_security)
