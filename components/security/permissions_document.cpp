#include "components/security/permissions_document.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <ctime>
#include <regex>
#include <utility>

namespace icosa::components::security {
namespace {

struct Element {
  std::string attributes;  // the text between the name and '>' of the start tag
  std::string content;     // the raw text between the start and end tags
};

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string trim(const std::string& text) {
  const auto first = std::find_if_not(text.begin(), text.end(), is_space);
  const auto last = std::find_if_not(text.rbegin(), text.rend(), is_space).base();
  return first < last ? std::string(first, last) : std::string();
}

// Where the end tag `</tag>` (whitespace allowed before '>') starts at or after `from`, and
// where it ends; npos when there is none.
std::pair<std::size_t, std::size_t> find_end_tag(const std::string& xml, const std::string& tag,
                                                 std::size_t from) {
  const std::string open = "</" + tag;
  for (std::size_t at = xml.find(open, from); at != std::string::npos;
       at = xml.find(open, at + 1)) {
    std::size_t end = at + open.size();
    while (end < xml.size() && is_space(xml[end])) ++end;
    if (end < xml.size() && xml[end] == '>') return {at, end + 1};
  }
  return {std::string::npos, std::string::npos};
}

// The elements named `tag` in `xml`, in order (not nested in one another).
std::vector<Element> elements(const std::string& xml, const std::string& tag) {
  std::vector<Element> found;
  const std::string open = "<" + tag;
  for (std::size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at + 1)) {
    const std::size_t after_name = at + open.size();
    if (after_name >= xml.size()) break;
    const char next = xml[after_name];
    if (next != '>' && next != '/' && !is_space(next)) continue;  // a longer name
    const std::size_t close = xml.find('>', after_name);
    if (close == std::string::npos) break;
    Element element;
    element.attributes = xml.substr(after_name, close - after_name);
    if (!element.attributes.empty() && element.attributes.back() == '/') {  // <tag/>
      element.attributes.pop_back();
      found.push_back(element);
      continue;
    }
    const auto [end, past_end] = find_end_tag(xml, tag, close + 1);
    if (end == std::string::npos) break;
    element.content = xml.substr(close + 1, end - close - 1);
    found.push_back(element);
    at = past_end - 1;
  }
  return found;
}

std::string decode_entities(const std::string& text) {
  static const std::pair<const char*, char> entities[] = {
      {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}, {"&amp;", '&'}};
  std::string decoded;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const auto& [entity, c] : entities) {
      if (text.compare(i, std::char_traits<char>::length(entity), entity) == 0) {
        decoded += c;
        i += std::char_traits<char>::length(entity);
        replaced = true;
        break;
      }
    }
    if (!replaced) decoded += text[i++];
  }
  return decoded;
}

// The trimmed text of the first element `tag` in `xml`, "" when there is none.
std::string first_text(const std::string& xml, const std::string& tag) {
  const auto found = elements(xml, tag);
  return found.empty() ? std::string() : decode_entities(trim(found.front().content));
}

std::string name_attribute(const std::string& attributes) {
  static const std::regex name(R"re((?:^|\s)name\s*=\s*(?:"([^"]*)"|'([^']*)'))re");
  std::smatch match;
  if (!std::regex_search(attributes, match, name)) return "";
  return decode_entities(match[1].matched ? match[1].str() : match[2].str());
}

// The attributes of an RFC 2253 name, split at unescaped ',' (type upper-cased, both parts
// trimmed).
std::vector<std::pair<std::string, std::string>> rdn_parts(const std::string& dn) {
  std::vector<std::string> pieces{""};
  for (std::size_t i = 0; i < dn.size(); ++i) {
    if (dn[i] == '\\' && i + 1 < dn.size()) {
      pieces.back() += dn.substr(i++, 2);
    } else if (dn[i] == ',' || dn[i] == ';') {
      pieces.emplace_back();
    } else {
      pieces.back() += dn[i];
    }
  }
  std::vector<std::pair<std::string, std::string>> parts;
  for (const auto& piece : pieces) {
    const std::size_t equals = piece.find('=');
    std::string type = trim(piece.substr(0, equals));
    std::transform(type.begin(), type.end(), type.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    parts.emplace_back(type, equals == std::string::npos ? "" : trim(piece.substr(equals + 1)));
  }
  return parts;
}

}  // namespace

std::vector<PermissionsGrant> permissions_grants(const std::string& xml) {
  std::vector<PermissionsGrant> grants;
  for (const Element& grant : elements(xml, "grant")) {
    const auto validity = elements(grant.content, "validity");
    const std::string times = validity.empty() ? std::string() : validity.front().content;
    grants.push_back(PermissionsGrant{
        name_attribute(grant.attributes), first_text(grant.content, "subject_name"),
        first_text(times, "not_before"), first_text(times, "not_after")});
  }
  return grants;
}

std::string format_utc(std::chrono::system_clock::time_point t, const char* format) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof(text), format, &utc);
  return text;
}

std::optional<std::chrono::system_clock::time_point> parse_xml_time(const std::string& text) {
  std::tm utc{};
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%n", &utc.tm_year, &utc.tm_mon,
                  &utc.tm_mday, &utc.tm_hour, &utc.tm_min, &utc.tm_sec, &consumed) != 6 ||
      utc.tm_mon < 1 || utc.tm_mon > 12 || utc.tm_mday < 1 || utc.tm_mday > 31 ||
      utc.tm_hour > 23 || utc.tm_min > 59 || utc.tm_sec > 60) {
    return std::nullopt;
  }
  std::string rest = text.substr(static_cast<std::size_t>(consumed));
  if (!rest.empty() && rest.front() == '.') {  // fractional seconds
    const std::size_t digits = rest.find_first_not_of("0123456789", 1);
    rest = digits == std::string::npos ? std::string() : rest.substr(digits);
  }
  long offset_s = 0;
  if (rest == "Z") {
    rest.clear();
  } else if (int hours = 0, minutes = 0, n = 0;
             rest.size() == 6 && (rest[0] == '+' || rest[0] == '-') &&
             std::sscanf(rest.c_str() + 1, "%2d:%2d%n", &hours, &minutes, &n) == 2 && n == 5) {
    offset_s = (rest[0] == '+' ? 1 : -1) * (hours * 3600L + minutes * 60L);
    rest.clear();
  }
  if (!rest.empty()) return std::nullopt;
  utc.tm_year -= 1900;
  utc.tm_mon -= 1;
  return std::chrono::system_clock::from_time_t(timegm(&utc) - offset_s);
}

bool same_distinguished_name(const std::string& a, const std::string& b) {
  return rdn_parts(a) == rdn_parts(b);
}

}  // namespace icosa::components::security
