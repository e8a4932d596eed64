#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

// What a participant checks in a DDS Security permissions document (the XML `icosa security
// init` writes, after its S/MIME signature is verified): each grant's subject and validity.
// Not a general XML parser: elements are found by name, their text trimmed and the five
// predefined entities decoded; comments and CDATA are not expected.

namespace icosa::components::security {

struct PermissionsGrant {
  std::string name;          // the grant's name attribute ("" when absent)
  std::string subject_name;  // e.g. "CN=robot1"
  std::string not_before;    // <validity> dateTime texts, "" when absent
  std::string not_after;
};

// The grants of `xml`, in document order (none when it has no <grant>).
std::vector<PermissionsGrant> permissions_grants(const std::string& xml);

// An XSD dateTime as the permissions documents write it ("2024-05-01T12:00:00", read as UTC,
// optionally with fractional seconds, "Z" or a "+hh:mm"/"-hh:mm" offset); nullopt when it
// is not one.
std::optional<std::chrono::system_clock::time_point> parse_xml_time(const std::string& text);

// `t` in UTC as strftime writes it with `format` (at most 31 characters): "%Y-%m-%dT%H:%M:%S"
// gives the dateTime parse_xml_time reads.
std::string format_utc(std::chrono::system_clock::time_point t, const char* format);

// Whether two distinguished names in RFC 2253 text ("CN=robot1,O=icosa") name the same
// subject: the same attributes in the same order, types compared without case, whitespace
// around '=' and ',' ignored.
bool same_distinguished_name(const std::string& a, const std::string& b);

}  // namespace icosa::components::security
