#include "components/runtime/parameters.hpp"

#include <sstream>

namespace icosa::runtime {

Parameters::Parameters() : fields_(YAML::Node(YAML::NodeType::Map), "", "params") {}

Parameters::Parameters(config::YamlField params) : fields_(std::move(params)) {
  if (fields_.defined()) fields_.expect_map();
}

config::YamlField Parameters::lookup(const std::string& key) {
  read_.insert(key);
  return fields_.child(key);
}

double Parameters::get_in_range(const std::string& key, double default_value, double min,
                                double max) {
  const config::YamlField field = lookup(key);
  if (!field.defined()) return default_value;
  const auto value = field.as<double>();
  if (value < min || value > max) {
    std::ostringstream problem;
    problem << "value " << value << " is out of range [" << min << ", " << max << "]";
    field.fail(problem.str());
  }
  return value;
}

bool Parameters::has(const std::string& key) const { return fields_.child(key).defined(); }

void Parameters::reject_unread() const {
  if (!fields_.defined()) return;
  std::string known;
  for (const auto& key : read_) known += (known.empty() ? "" : ", ") + key;
  for (const auto& entry : fields_.node()) {
    const auto key = entry.first.as<std::string>();
    if (read_.count(key) == 0) {
      config::YamlField(entry.first, fields_.file(), fields_.path() + "." + key)
          .fail("unknown parameter (this component reads: " +
                (known.empty() ? std::string("none") : known) + ")");
    }
  }
}

}  // namespace icosa::runtime
