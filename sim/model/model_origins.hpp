#pragma once

#include <string>

#include "sim/config/yaml_field.hpp"
#include "sim/model/tensegrity_model.hpp"

// Internal to sim/model: how the loader, the overrides and validate() remember
// and report where a model's values came from.
namespace icosa::sim::model::detail {

// Remembers that the model value at `key` (e.g. "muscles[5].rest_length_m")
// was read from `field`.
void record_origin(TensegrityModel& model, const std::string& key, const config::YamlField& field);

// Where the value at `key` came from: its own origin, else that of the
// nearest enclosing entry ("muscles[5]", then "muscles"), else the model file.
config::ConfigLocation locate(const TensegrityModel& model, const std::string& key);

// One ConfigError at the origin of `key`.
[[noreturn]] void fail_at(const TensegrityModel& model, const std::string& key,
                          const std::string& problem);

// "muscles[5] (m5)": how messages name an entry, by index and by name.
std::string describe_rod(const TensegrityModel& model, std::size_t index);
std::string describe_muscle(const TensegrityModel& model, std::size_t index);

// Reads the keys of a motor: / contact: mapping that are present into the
// model (used by the loader and by apply_overrides); unknown keys are errors.
void read_motor(TensegrityModel& model, const config::YamlField& motor);
void read_contact(TensegrityModel& model, const config::YamlField& contact);

// Reads `key` from `field` when present into `value` and records its origin
// under `model_key`; returns whether it was present.
bool read_number(TensegrityModel& model, const std::string& model_key,
                 const config::YamlField& field, const std::string& key, double& value);

}  // namespace icosa::sim::model::detail
