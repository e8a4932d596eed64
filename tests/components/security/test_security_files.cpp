// The checks a participant's security files pass before Fast DDS sees them, on real files
// `init_security` writes: the permissions document's grants (subject, validity) read from
// its XML, matched against the identity certificate's subject as distinguished names.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <functional>
#include <iterator>

#include "components/security/certificates.hpp"
#include "components/security/permissions_document.hpp"
#include "components/security/security_error.hpp"
#include "components/security/security_files.hpp"
#include "components/security/security_init.hpp"

namespace icosa::components::security {
namespace {

namespace fs = std::filesystem;
using std::chrono::system_clock;

system_clock::time_point utc(int year, int month, int day, int hour, int minute, int second) {
  std::tm t{};
  t.tm_year = year - 1900;
  t.tm_mon = month - 1;
  t.tm_mday = day;
  t.tm_hour = hour;
  t.tm_min = minute;
  t.tm_sec = second;
  return system_clock::from_time_t(timegm(&t));
}

// The message `body` throws as a SecurityError ("" when it throws nothing).
std::string security_error_of(const std::function<void()>& body) {
  try {
    body();
  } catch (const SecurityError& error) {
    return error.what();
  }
  return "";
}

TEST(PermissionsDocument, ReadsTheGrantInitWrites) {
  const auto from = utc(2024, 5, 1, 12, 0, 0);
  const auto until = utc(2024, 5, 3, 12, 30, 15);
  const auto grants = permissions_grants(permissions_xml("robot1", false, "real", from, until));
  ASSERT_EQ(grants.size(), 1u);
  EXPECT_EQ(grants[0].name, "robot1");
  EXPECT_EQ(grants[0].subject_name, "CN=robot1");
  EXPECT_EQ(parse_xml_time(grants[0].not_before), from);
  EXPECT_EQ(parse_xml_time(grants[0].not_after), until);
}

TEST(PermissionsDocument, ReadsGrantsWrittenByHand) {
  const auto grants = permissions_grants(R"(<?xml version="1.0"?>
<dds><permissions>
  <grant name = 'a&amp;b' >
    <subject_name>
       CN = robot, O=icosa &amp; co
    </subject_name>
    <validity>
      <not_before >2020-01-01T00:00:00Z</not_before>
      <not_after>2030-01-01T00:00:00</not_after >
    </validity>
    <default>DENY</default>
  </grant>
  <grant><subject_name>CN=other</subject_name></grant>
  <grants_are_not_this/>
</permissions></dds>)");
  ASSERT_EQ(grants.size(), 2u);
  EXPECT_EQ(grants[0].name, "a&b");
  EXPECT_EQ(grants[0].subject_name, "CN = robot, O=icosa & co");
  EXPECT_EQ(grants[0].not_before, "2020-01-01T00:00:00Z");
  EXPECT_EQ(grants[0].not_after, "2030-01-01T00:00:00");
  EXPECT_EQ(grants[1].name, "");
  EXPECT_EQ(grants[1].subject_name, "CN=other");
  EXPECT_EQ(grants[1].not_after, "");
  EXPECT_TRUE(permissions_grants("<dds><permissions/></dds>").empty());
}

TEST(PermissionsDocument, ReadsXmlDateTimes) {
  const auto t = utc(2024, 5, 1, 12, 0, 0);
  EXPECT_EQ(parse_xml_time("2024-05-01T12:00:00"), t);
  EXPECT_EQ(parse_xml_time("2024-05-01T12:00:00Z"), t);
  EXPECT_EQ(parse_xml_time("2024-05-01T12:00:00.250Z"), t);
  EXPECT_EQ(parse_xml_time("2024-05-01T14:00:00+02:00"), t);
  EXPECT_EQ(parse_xml_time("2024-05-01T11:30:00-00:30"), t);
  for (const char* bad : {"", "2024-05-01", "2024-13-01T00:00:00", "2024-05-01T12:00:00 x",
                          "2024-05-01T12:00:00+2", "tomorrow"}) {
    EXPECT_FALSE(parse_xml_time(bad)) << "'" << bad << "'";
  }
}

TEST(PermissionsDocument, ComparesDistinguishedNames) {
  EXPECT_TRUE(same_distinguished_name("CN=robot1", "CN=robot1"));
  EXPECT_TRUE(same_distinguished_name(" cn = robot1 ", "CN=robot1"));
  EXPECT_TRUE(same_distinguished_name("CN=robot1, O=icosa", "CN = robot1 ,O= icosa"));
  EXPECT_FALSE(same_distinguished_name("CN=robot1", "CN=robot"));
  EXPECT_FALSE(same_distinguished_name("CN=robot1", "CN=Robot1"));  // values keep their case
  EXPECT_FALSE(same_distinguished_name("CN=robot1,O=icosa", "O=icosa,CN=robot1"));
  EXPECT_FALSE(same_distinguished_name("CN=a\\,b", "CN=a,b"));
  EXPECT_FALSE(same_distinguished_name("CN=robot1", ""));
}

class SecurityFilesCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = "/tmp/icosa_security_files_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    SecurityInitOptions options;
    options.dir = dir_;
    options.participants = {"robot1", "commander"};
    options.commanders = {"commander"};
    options.valid_from = system_clock::now() - std::chrono::hours(1);
    options.valid_until = system_clock::now() + std::chrono::hours(48);
    init_security(options);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Signs `xml` as `identity`'s permissions with the permissions CA, as init does.
  void sign_permissions(const std::string& identity, const std::string& xml) const {
    const Certificate ca = read_certificate(dir_ / "permissions_ca.pem");
    const Key key = read_key(dir_ / "ca" / "permissions_ca.key");
    std::ofstream(security_files(dir_, identity).permissions)
        << smime_sign(xml, ca.get(), key.get());
  }

  fs::path dir_;
};

TEST_F(SecurityFilesCheck, TheIdentityCertificatesSubjectIsItsCommonName) {
  const Certificate certificate = read_certificate(dir_ / "identities" / "robot1.pem");
  EXPECT_EQ(subject_name(certificate.get()), "CN=robot1");
  const auto content = smime_verified_content(dir_ / "permissions" / "robot1.p7s",
                                              read_certificate(dir_ / "permissions_ca.pem").get());
  ASSERT_TRUE(content);
  std::string text = *content;  // S/MIME's canonical text ends lines in CRLF
  text.erase(std::remove(text.begin(), text.end(), '\r'), text.end());
  EXPECT_EQ(text, [&] {
    std::ifstream in(dir_ / "permissions" / "robot1.xml");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }());
}

TEST_F(SecurityFilesCheck, AnotherParticipantsPermissionsAreRefused) {
  EXPECT_EQ(security_error_of([&] { check_security_files(dir_, "robot1"); }), "");
  fs::copy_file(dir_ / "permissions" / "commander.p7s", dir_ / "permissions" / "robot1.p7s",
                fs::copy_options::overwrite_existing);
  const std::string error = security_error_of([&] { check_security_files(dir_, "robot1"); });
  EXPECT_NE(error.find("robot1.p7s grants the subject 'CN=commander', not 'CN=robot1'"),
            std::string::npos)
      << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_EQ(security_error_of([&] { check_security_files(dir_, "commander"); }), "");
}

TEST_F(SecurityFilesCheck, PermissionsOutsideTheirValidityAreRefused) {
  const auto now = system_clock::now();
  const auto day = std::chrono::hours(24);
  sign_permissions("robot1", permissions_xml("robot1", false, "real", now - 2 * day, now - day));
  EXPECT_NE(security_error_of([&] { check_security_files(dir_, "robot1"); }).find("expired"),
            std::string::npos);
  sign_permissions("robot1", permissions_xml("robot1", false, "real", now + day, now + 2 * day));
  EXPECT_NE(security_error_of([&] { check_security_files(dir_, "robot1"); }).find("not valid yet"),
            std::string::npos);
  // Fast DDS takes the first grant of the subject valid now: an expired one before it is
  // harmless.
  std::string two = permissions_xml("robot1", false, "real", now - 2 * day, now - day);
  const std::string second = permissions_xml("robot1", false, "real", now - day, now + day);
  const auto grant_of = [](const std::string& xml) {
    const auto from = xml.find("<grant ");
    return xml.substr(from, xml.find("</grant>") + 8 - from);
  };
  two.insert(two.find("</grant>") + 8, grant_of(second));
  sign_permissions("robot1", two);
  EXPECT_EQ(security_error_of([&] { check_security_files(dir_, "robot1"); }), "");
  // A name spelled with other spacing is the same subject.
  std::string spaced = permissions_xml("robot1", false, "real", now - day, now + day);
  spaced.replace(spaced.find("CN=robot1<"), 10, " CN = robot1 <");
  sign_permissions("robot1", spaced);
  EXPECT_EQ(security_error_of([&] { check_security_files(dir_, "robot1"); }), "");
}

}  // namespace
}  // namespace icosa::components::security
