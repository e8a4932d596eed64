#include "coordination/experiments/experiment_file.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "coordination/experiments/experiment_kind.hpp"
#include "coordination/experiments/run_seed.hpp"
#include "sim/config/config_error.hpp"
#include "sim/config/text_file.hpp"
#include "sim/config/yaml_bounds.hpp"

namespace icosa::coordination::experiments {
namespace {

// Bump when the run files' meaning changes, so old output folders are refused.
constexpr const char* kFingerprintVersion = "icosa-experiment-1";

// A canonical text of a YAML node: independent of layout, flow or block style and
// comments; keys keep their order.
void canonical(const YAML::Node& node, std::string& out) {
  if (node.IsMap()) {
    out += '{';
    for (const auto& entry : node) {
      canonical(entry.first, out);
      out += ':';
      canonical(entry.second, out);
      out += ',';
    }
    out += '}';
  } else if (node.IsSequence()) {
    out += '[';
    for (const auto& item : node) {
      canonical(item, out);
      out += ',';
    }
    out += ']';
  } else if (node.IsScalar()) {
    out += std::to_string(node.Scalar().size()) + '\'' + node.Scalar();
  } else {
    out += '~';
  }
}

std::string fingerprint_of(const ExperimentFile& file) {
  std::string text = std::string(kFingerprintVersion) + "\nkind " + file.kind + "\nseed " +
                     std::to_string(file.seed) + "\nparams ";
  canonical(file.params.node(), text);
  return fmt::format("{:016x}", fnv1a64(text));
}

ExperimentFile parse(const sim::config::YamlField& root, std::string text,
                     const std::filesystem::path& path) {
  root.expect_keys({"kind", "description", "runs", "seed", "threads", "params"});
  ExperimentFile file;
  file.path = path;
  file.text = std::move(text);

  const sim::config::YamlField kind = root.child("kind");
  if (!kind.defined()) {
    root.fail("missing field 'kind' (one of: " + [] {
      std::string known;
      for (const auto& name : experiment_kind_names()) known += (known.empty() ? "" : ", ") + name;
      return known.empty() ? std::string("none registered") : known;
    }() + ")");
  }
  file.kind = kind.as<std::string>();
  const auto names = experiment_kind_names();
  if (std::find(names.begin(), names.end(), file.kind) == names.end()) {
    std::string known;
    for (const auto& name : names) known += (known.empty() ? "" : ", ") + name;
    kind.fail("unknown experiment kind '" + file.kind +
              "' (known kinds: " + (known.empty() ? "none registered" : known) + ")");
  }
  if (const auto field = root.child("description"); field.defined()) {
    file.description = field.as<std::string>();
  }
  if (const auto field = root.child("runs"); field.defined()) {
    file.runs = field.as<int>();
    if (file.runs < 1) field.fail("runs must be at least 1, got " + std::to_string(file.runs));
  }
  if (const auto field = root.child("seed"); field.defined()) {
    const auto seed = field.as<std::int64_t>();
    if (seed < 0) field.fail("seed must be a non-negative integer, got " + std::to_string(seed));
    file.seed = static_cast<std::uint64_t>(seed);
  }
  if (const auto field = root.child("threads"); field.defined()) {
    file.threads = field.as<int>();
    if (file.threads < 0) {
      field.fail("threads must be 0 (all cores) or more, got " + std::to_string(file.threads));
    }
  }
  if (const auto field = root.child("params"); field.defined()) {
    field.expect_map();
    file.params = field;
  } else {
    file.params = sim::config::YamlField(YAML::Node(YAML::NodeType::Map), root.file(), "params");
  }
  file.fingerprint = fingerprint_of(file);
  return file;
}

}  // namespace

ExperimentFile load_experiment_file(const std::filesystem::path& path) {
  ExperimentFile file = parse_experiment_file(
      sim::config::read_text_file(path, "experiment file", sim::config::YamlLimits{}.max_bytes + 1),
      path.string());
  file.path = path;
  return file;
}

ExperimentFile parse_experiment_file(const std::string& text, const std::string& file_label) {
  const sim::config::YamlField root = sim::config::YamlField::load_string(text, file_label);
  if (!root.defined()) root.fail("the experiment file is empty (it needs at least 'kind:')");
  return parse(root, text, file_label);
}

}  // namespace icosa::coordination::experiments
