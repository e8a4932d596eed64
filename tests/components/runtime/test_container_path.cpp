#include "components/runtime/container_path.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "components/runtime/parameters.hpp"
#include "sim/config/config_directory.hpp"
#include "tests/components/runtime/config_error_text.hpp"

namespace icosa::components::runtime {
namespace {

namespace fs = std::filesystem;

// A folder of its own under the system's temporary one, removed at the end.
class TempFolder {
 public:
  TempFolder() : path_(fs::temp_directory_path() / ("icosa_paths_" + std::to_string(getpid()))) {
    fs::create_directories(path_);
  }
  ~TempFolder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

sim::config::YamlField field_in(const fs::path& file, const std::string& value) {
  return sim::config::YamlField::load_string("path: " + value + "\n", file.string()).child("path");
}

TEST(ContainerPath, ARelativePathIsRelativeToTheFileThatNamesIt) {
  EXPECT_EQ(resolve_container_path(field_in("/missions/a/run.yaml", "../worlds/w.yaml")),
            fs::path("/missions/a/../worlds/w.yaml"));
  EXPECT_EQ(resolve_container_path(field_in("missions/run.yaml", "w.yaml")),
            fs::path("missions/w.yaml"));
  EXPECT_EQ(resolve_container_path(field_in("/missions/run.yaml", "/abs/w.yaml")),
            fs::path("/abs/w.yaml"));
}

TEST(ContainerPath, TheConfigSubstitutionNamesTheShippedConfig) {
  const fs::path world = resolve_container_path(
      field_in("/anywhere/run.yaml", "$(icosa_config)/worlds/poi_field.yaml"));
  EXPECT_EQ(world, sim::config::config_directory() / "worlds/poi_field.yaml");
  EXPECT_TRUE(fs::is_regular_file(world)) << world;
}

TEST(ContainerPath, MistakesNameTheField) {
  for (const std::string& value :
       {std::string("''"), std::string("$(icosa_share)/x.yaml"), std::string("$(icosa_config)x")}) {
    const std::string message =
        config_error_of([&] { resolve_container_path(field_in("/m/run.yaml", value)); });
    EXPECT_NE(message.find("/m/run.yaml:1:"), std::string::npos) << value << ": " << message;
    EXPECT_NE(message.find("field 'path'"), std::string::npos) << value << ": " << message;
  }
}

TEST(ContainerPath, AnInputFileParameterIsResolvedWhereItIsWritten) {
  const TempFolder folder;
  std::ofstream(folder.path() / "world.yaml") << "robots: []\n";
  const fs::path mission = folder.path() / "mission.yaml";
  std::ofstream(mission) << "params:\n  world_file: world.yaml\n  policy_file: gone.yaml\n";
  Parameters params(sim::config::YamlField::load_file(mission).child("params"));
  params.set_component("roller3");
  EXPECT_EQ(params.get_input_file("world_file"), folder.path() / "world.yaml");
  EXPECT_EQ(params.get_input_file("absent"), fs::path());

  // A missing file names the mission file, line, component and field.
  const std::string message =
      config_error_of([&] { params.get_input_file("policy_file", "learn one first"); });
  EXPECT_NE(message.find(mission.string() + ":3:"), std::string::npos) << message;
  EXPECT_NE(message.find("params.policy_file"), std::string::npos) << message;
  EXPECT_NE(message.find("component 'roller3'"), std::string::npos) << message;
  EXPECT_NE(message.find((folder.path() / "gone.yaml").string()), std::string::npos) << message;
  EXPECT_NE(message.find("learn one first"), std::string::npos) << message;

  const std::string missing = config_error_of([&] { params.require_input_file("summary_in"); });
  EXPECT_NE(missing.find("component 'roller3': missing required parameter 'summary_in'"),
            std::string::npos)
      << missing;
}

}  // namespace
}  // namespace icosa::components::runtime
