#include "components/viewer/web_path.hpp"

#include <string>
#include <vector>

namespace icosa::components::viewer {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The segments of an absolute, decoded path; nullopt when one could climb out or is not a
// plain name. Empty segments (`//`) and `.` are dropped, as a file system would.
std::optional<std::vector<std::string>> safe_segments(std::string_view path) {
  std::vector<std::string> segments;
  std::size_t start = 1;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string_view segment = path.substr(start, end - start);
    if (segment == "..") return std::nullopt;
    if (segment.find('\\') != std::string_view::npos) return std::nullopt;
    if (!segment.empty() && segment != ".") segments.emplace_back(segment);
    start = end + 1;
  }
  return segments;
}

bool lies_inside(const std::filesystem::path& file, const std::filesystem::path& base) {
  auto f = file.begin();
  for (auto b = base.begin(); b != base.end(); ++b, ++f) {
    if (f == file.end() || *f != *b) return false;
  }
  return f != file.end();  // strictly below the base, not the base itself
}

}  // namespace

std::optional<std::string> percent_decode(std::string_view text) {
  std::string decoded;
  decoded.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      decoded += text[i];
      continue;
    }
    if (i + 2 >= text.size()) return std::nullopt;
    const int high = hex_value(text[i + 1]);
    const int low = hex_value(text[i + 2]);
    if (high < 0 || low < 0) return std::nullopt;
    const char c = static_cast<char>(high * 16 + low);
    if (c == '\0') return std::nullopt;
    decoded += c;
    i += 2;
  }
  return decoded;
}

std::optional<std::filesystem::path> resolve_web_path(const std::filesystem::path& web_root,
                                                      std::string_view target) {
  target = target.substr(0, target.find_first_of("?#"));
  const auto decoded = percent_decode(target);
  if (!decoded || decoded->empty() || decoded->front() != '/') return std::nullopt;
  auto segments = safe_segments(*decoded);
  if (!segments) return std::nullopt;
  if (segments->empty()) segments->push_back("index.html");

  std::filesystem::path base = web_root;
  std::size_t first = 0;
  if (segments->front() == "vendor") {
    base /= "node_modules";
    first = 1;
  }
  std::error_code error;
  const std::filesystem::path canonical_base = std::filesystem::canonical(base, error);
  if (error) return std::nullopt;
  std::filesystem::path file = canonical_base;
  for (std::size_t i = first; i < segments->size(); ++i) file /= (*segments)[i];
  const std::filesystem::path canonical_file = std::filesystem::canonical(file, error);
  if (error || !lies_inside(canonical_file, canonical_base)) return std::nullopt;
  if (!std::filesystem::is_regular_file(canonical_file, error)) return std::nullopt;
  return canonical_file;
}

}  // namespace icosa::components::viewer
