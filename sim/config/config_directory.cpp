#include "sim/config/config_directory.hpp"

#include <dlfcn.h>

#include <cstdlib>

namespace icosa::sim::config {

std::filesystem::path config_directory() {
  if (const char* dir = std::getenv("ICOSA_CONFIG_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  return shared_data_directory() / "config";
}

std::filesystem::path shared_data_directory() {
  // The shared object holding this function: <prefix>/<libdir>/libicosa_config.so.
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&shared_data_directory), &info) == 0 ||
      info.dli_fname == nullptr) {
    return ".";  // Not expected on Linux; the working directory is the last resort.
  }
  const std::filesystem::path library = std::filesystem::weakly_canonical(info.dli_fname);
  // ICOSA_LIBDIR_TO_CONFIG is relative ("../share/icosa/config"): no absolute path is built in.
  return (library.parent_path() / ICOSA_LIBDIR_TO_CONFIG).lexically_normal().parent_path();
}

}  // namespace icosa::sim::config
