#include "coordination/locomotion/file_kind.hpp"

#include "sim/config/yaml_field.hpp"

namespace icosa::locomotion {

std::string kind_of_file(const std::filesystem::path& file, const std::string& known_kinds) {
  const config::YamlField root = config::YamlField::load_file(file);
  root.expect_map();
  const config::YamlField kind = root.child("kind");
  if (!kind.defined()) kind.fail("kind is required (" + known_kinds + ")");
  return kind.as<std::string>();
}

}  // namespace icosa::locomotion
