#pragma once

#include <filesystem>

namespace icosa::sim::config {

// Where icosa's shipped configuration (robot presets, example worlds and missions) lives:
// $ICOSA_CONFIG_DIR when set, else `share/icosa/config` of the prefix this library was
// installed to (found from the library's own location, so an installed tree can move). The
// build tree mirrors that layout, so programs run from it find the source tree's config/.
std::filesystem::path config_directory();

// `share/icosa` of the prefix this library was installed to (or the build tree's mirror of
// it): the shipped config, IDL and viewer page lie under it.
std::filesystem::path shared_data_directory();

}  // namespace icosa::sim::config
