#include <utility>

#include "sim/model/model_origins.hpp"
#include "sim/model/tensegrity_model.hpp"

namespace icosa::sim::model {
namespace {

using config::YamlField;
using detail::read_number;
using detail::record_origin;

std::string muscle_key(std::size_t index, const std::string& field) {
  return "muscles[" + std::to_string(index) + "]." + field;
}

// muscles: {stiffness_n_m, damping_n_s_m, rest_length_m}, set on every muscle.
void override_muscles(TensegrityModel& model, const YamlField& muscles) {
  muscles.expect_keys({"stiffness_n_m", "damping_n_s_m", "rest_length_m"});
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    MuscleSpec& muscle = model.muscles[i];
    detail::read_number(model, muscle_key(i, "stiffness_n_m"), muscles, "stiffness_n_m",
                        muscle.stiffness_n_m);
    detail::read_number(model, muscle_key(i, "damping_n_s_m"), muscles, "damping_n_s_m",
                        muscle.damping_n_s_m);
    detail::read_number(model, muscle_key(i, "rest_length_m"), muscles, "rest_length_m",
                        muscle.rest_length_m);
  }
}

// rods: {mass_kg, radius_m, tube_mass_fraction}, set on every rod.
void override_rods(TensegrityModel& model, const YamlField& rods) {
  rods.expect_keys({"mass_kg", "radius_m", "tube_mass_fraction"});
  for (std::size_t i = 0; i < model.rods.size(); ++i) {
    const std::string key = "rods[" + std::to_string(i) + "].";
    detail::read_number(model, key + "mass_kg", rods, "mass_kg", model.rods[i].mass_kg);
    detail::read_number(model, key + "radius_m", rods, "radius_m", model.rods[i].radius_m);
    detail::read_number(model, key + "tube_mass_fraction", rods, "tube_mass_fraction",
                        model.rods[i].tube_mass_fraction);
  }
}

// rest_lengths_m: one number per muscle, in muscle order.
void override_rest_lengths(TensegrityModel& model, const YamlField& lengths) {
  const auto values = lengths.as<std::vector<double>>();
  if (values.size() != model.muscles.size()) {
    lengths.fail("expected " + std::to_string(model.muscles.size()) +
                 " rest lengths (one per muscle), got " + std::to_string(values.size()));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    model.muscles[i].rest_length_m = values[i];
    detail::record_origin(model, muscle_key(i, "rest_length_m"), lengths.item(i));
  }
}

// disabled_muscles: zero-based indices of muscles that break (exert no force).
void override_disabled(TensegrityModel& model, const YamlField& disabled) {
  const auto indices = disabled.as<std::vector<int>>();
  const int count = static_cast<int>(model.muscles.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] < 0 || indices[i] >= count) {
      disabled.item(i).fail("muscle " + std::to_string(indices[i]) +
                            " does not exist (muscles are 0.." + std::to_string(count - 1) + ")");
    }
    model.muscles[static_cast<std::size_t>(indices[i])].enabled = false;
  }
}

}  // namespace

void apply_overrides(TensegrityModel& model, const YamlField& overrides) {
  if (!overrides.defined()) return;
  overrides.expect_keys(
      {"motor", "contact", "muscles", "rods", "rest_lengths_m", "disabled_muscles"});
  // Work on a copy so that a bad override leaves the caller's model intact.
  TensegrityModel changed = model;
  if (const YamlField motor = overrides.child("motor"); motor.defined()) {
    detail::read_motor(changed, motor);
  }
  if (const YamlField contact = overrides.child("contact"); contact.defined()) {
    detail::read_contact(changed, contact);
  }
  const YamlField muscles = overrides.child("muscles");
  const YamlField lengths = overrides.child("rest_lengths_m");
  if (muscles.defined()) {
    if (lengths.defined() && muscles.child("rest_length_m").defined()) {
      lengths.fail(
          "give either muscles.rest_length_m (all muscles) or rest_lengths_m (each), not both");
    }
    override_muscles(changed, muscles);
  }
  if (const YamlField rods = overrides.child("rods"); rods.defined()) override_rods(changed, rods);
  if (lengths.defined()) override_rest_lengths(changed, lengths);
  if (const YamlField disabled = overrides.child("disabled_muscles"); disabled.defined()) {
    override_disabled(changed, disabled);
  }
  validate(changed);
  changed.hull_faces = compute_hull_faces(changed);
  model = std::move(changed);
}

}  // namespace icosa::sim::model
