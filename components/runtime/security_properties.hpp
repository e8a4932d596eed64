#pragma once

#include <string>
#include <utility>
#include <vector>

#include "components/security/security_files.hpp"

namespace icosa::components::runtime {

// The Fast DDS 2.9 participant properties that turn on DDS Security with these files:
// PKI-DH authentication, Access-Permissions access control, AES-GCM-GMAC encryption.
std::vector<std::pair<std::string, std::string>> security_properties(
    const security::SecurityFiles& files);

}  // namespace icosa::components::runtime
