// The viewer's request-target -> file mapping on its own: percent decoding and the checks a
// path must pass to be served (the HTTP test drives the same code through the real server).
#include "components/viewer/web_path.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>

namespace icosa::components::viewer {
namespace {

TEST(PercentDecode, DecodesEscapesAndRefusesBrokenOnes) {
  EXPECT_EQ(percent_decode("/a%20b%2Fc%2e"), "/a b/c.");
  EXPECT_EQ(percent_decode("plain"), "plain");
  EXPECT_EQ(percent_decode("%41%6a"), "Aj");
  EXPECT_FALSE(percent_decode("%"));
  EXPECT_FALSE(percent_decode("%4"));
  EXPECT_FALSE(percent_decode("%g1"));
  EXPECT_FALSE(percent_decode("a%00b")) << "an encoded NUL would cut the path short";
}

TEST(ResolveWebPath, MapsOnlyIntoTheCanonicalRoot) {
  std::string pattern = "/tmp/icosa_web_path_XXXXXX";
  ASSERT_NE(mkdtemp(pattern.data()), nullptr);
  const std::filesystem::path top = pattern;
  std::filesystem::create_directories(top / "web" / "node_modules" / "p");
  std::ofstream(top / "web" / "index.html") << "x";
  std::ofstream(top / "web" / "node_modules" / "p" / "m.js") << "x";
  std::ofstream(top / "outside.txt") << "x";
  // The root itself may be reached through a symlink: what it points to is the root.
  std::filesystem::create_directory_symlink(top / "web", top / "alias");
  const auto canonical_index = std::filesystem::canonical(top / "web" / "index.html");

  EXPECT_EQ(resolve_web_path(top / "web", "/"), canonical_index);
  EXPECT_EQ(resolve_web_path(top / "alias", "/index.html"), canonical_index);
  EXPECT_EQ(resolve_web_path(top / "web", "/vendor/p/m.js"),
            std::filesystem::canonical(top / "web" / "node_modules" / "p" / "m.js"));
  EXPECT_FALSE(resolve_web_path(top / "web", "/../outside.txt"));
  EXPECT_FALSE(resolve_web_path(top / "web", "//" + (top / "outside.txt").string()));
  EXPECT_FALSE(resolve_web_path(top / "web", "/vendor/../index.html"))
      << "`..` is refused outright, even when it would land inside";
  EXPECT_FALSE(resolve_web_path(top / "web", "index.html")) << "a target starts with /";
  EXPECT_FALSE(resolve_web_path(top / "nonexistent", "/index.html"));
  std::filesystem::remove_all(top);
}

}  // namespace
}  // namespace icosa::components::viewer
