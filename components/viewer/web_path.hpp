#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

namespace icosa::components::viewer {

// The file an HTTP request target names under the viewer's web root, or nullopt when it names
// nothing there. `/vendor/...` maps to web_root/node_modules/... (the page's npm packages).
// The target is percent-decoded, split into segments, and refused when a segment is `..` or
// holds a NUL or backslash; the joined path is then canonicalised (symlinks resolved) and
// served only when it still lies inside the canonical base folder and is a regular file. So
// `//etc/passwd`, `/./../x`, `/%2e%2e/x` and a symlink that points out all give nullopt.
std::optional<std::filesystem::path> resolve_web_path(const std::filesystem::path& web_root,
                                                      std::string_view target);

// Decodes %XX escapes; nullopt for a malformed escape or an encoded NUL.
std::optional<std::string> percent_decode(std::string_view text);

}  // namespace icosa::components::viewer
