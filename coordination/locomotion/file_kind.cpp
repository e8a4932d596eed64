#include "coordination/locomotion/file_kind.hpp"

#include "sim/config/yaml_field.hpp"

namespace icosa::coordination::locomotion {

std::string kind_of_file(const std::filesystem::path& file, const std::string& known_kinds) {
  const sim::config::YamlField root = sim::config::YamlField::load_file(file);
  root.expect_map();
  const sim::config::YamlField kind = root.child("kind");
  if (!kind.defined()) kind.fail("kind is required (" + known_kinds + ")");
  return kind.as<std::string>();
}

PolicyYaml read_policy_yaml(const std::filesystem::path& file, const std::string& kind,
                            std::initializer_list<std::string_view> keys) {
  const sim::config::YamlField root = sim::config::YamlField::load_file(file);
  root.expect_map();
  // The kind first: an open-loop policy handed to flop and roll is the wrong file, not a
  // flop-and-roll policy with an unknown field period_s.
  const sim::config::YamlField kind_field = root.child("kind");
  if (!kind_field.defined()) kind_field.fail("kind is required (" + kind + " here)");
  if (const auto found = kind_field.as<std::string>(); found != kind) {
    kind_field.fail("kind is " + found + ", but a " + kind + " policy is needed here");
  }
  root.expect_keys(keys);
  const sim::config::YamlField model = root.child("model");
  if (!model.defined()) model.fail("model is required");
  return {root, model.as<std::string>()};
}

}  // namespace icosa::coordination::locomotion
