#include "coordination/helm/policy_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "coordination/helm/abstract_poi_domain.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/config/config_error.hpp"
#include "sim/config/text_file.hpp"

namespace icosa::coordination::helm {

nlohmann::json policy_to_json(const std::string& kind, nlohmann::json state,
                              const learners::TileCoder& coder,
                              const std::vector<learners::LinearSarsa>& learners) {
  nlohmann::json stored = nlohmann::json::array();
  for (const auto& learner : learners) stored.push_back(learner.to_json());
  return {{"kind", kind},
          {"version", 1},
          {"state", std::move(state)},
          {"coder", coder.to_json()},
          {"learners", std::move(stored)}};
}

void check_policy_header(const nlohmann::json& json, const std::string& kind,
                         const std::string& label) {
  if (!json.is_object() || json.value("kind", "") != kind) {
    throw std::invalid_argument("not a " + label + " (kind is not " + kind + ")");
  }
  if (!json.contains("version") || !json.at("version").is_number_integer() ||
      json.at("version").get<int>() != 1) {
    throw std::invalid_argument("unsupported " + label + " version");
  }
}

std::vector<learners::LinearSarsa> policy_learners(const nlohmann::json& json,
                                                   const learners::TileCoder& coder,
                                                   const std::string& label) {
  try {
    const auto& learners = json.at("learners");
    if (!learners.is_array() || learners.empty()) {
      throw std::invalid_argument(label + ": no learners");
    }
    const learners::TileCoder stored = learners::TileCoder::from_json(json.at("coder"));
    if (stored.feature_count() != coder.feature_count() || stored.tiles() != coder.tiles() ||
        stored.tilings() != coder.tilings()) {
      throw std::invalid_argument(label + ": the tile coder does not match the state");
    }
    std::vector<learners::LinearSarsa> out;
    for (std::size_t i = 0; i < learners.size(); ++i) {
      learners::LinearSarsa learner = learners::LinearSarsa::from_json(learners[i]);
      if (learner.feature_count() != coder.feature_count() ||
          learner.actions() != kAbstractActions) {
        throw std::invalid_argument(label + ": learner " + std::to_string(i) +
                                    " does not fit the tile coder");
      }
      out.push_back(std::move(learner));
    }
    return out;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(label + ": " + e.what());
  }
}

void save_policy_file(const std::filesystem::path& file, const nlohmann::json& json) {
  sim::config::write_file_atomically(file, json.dump() + "\n");
}

nlohmann::json read_policy_json(const std::filesystem::path& file, const std::string& label) {
  const std::string text = sim::config::read_text_file(file, label + " file");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    fail_policy_file(file, std::string("not valid JSON: ") + e.what());
  }
}

void fail_policy_file(const std::filesystem::path& file, const std::string& why) {
  throw sim::config::ConfigError(file.string() + ": " + why);
}

}  // namespace icosa::coordination::helm
