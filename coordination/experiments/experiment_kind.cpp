#include "coordination/experiments/experiment_kind.hpp"

#include <mutex>

#include "sim/config/config_error.hpp"

namespace icosa::coordination::experiments {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, ExperimentFactory> factories;
};

Registry& registry() {
  static Registry instance;
  return instance;
}

}  // namespace

void register_experiment_kind(const std::string& kind, ExperimentFactory factory) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  // Registering a name again replaces it, so registration functions may run twice.
  r.factories[kind] = std::move(factory);
}

std::unique_ptr<ExperimentKind> make_experiment_kind(const std::string& kind,
                                                     const sim::config::YamlField& params) {
  ExperimentFactory factory;
  {
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    const auto found = r.factories.find(kind);
    if (found != r.factories.end()) factory = found->second;
  }
  if (!factory) {
    std::string known;
    for (const auto& name : experiment_kind_names()) known += (known.empty() ? "" : ", ") + name;
    throw sim::config::ConfigError("unknown experiment kind '" + kind + "' (known kinds: " +
                                   (known.empty() ? "none registered" : known) + ")");
  }
  auto made = factory(params);
  if (!made) throw std::logic_error("experiment kind '" + kind + "': factory returned nothing");
  return made;
}

std::vector<std::string> experiment_kind_names() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& entry : r.factories) names.push_back(entry.first);
  return names;  // sorted: std::map order
}

}  // namespace icosa::coordination::experiments
