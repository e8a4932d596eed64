#include "components/sensing/headless/sensing_variants.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace icosa::components::sensing::headless {
namespace {

SensingVariant estimated(std::string name) {
  SensingVariant v;
  v.name = std::move(name);
  return v;
}

SensingVariant with_fault(std::string name, sim::sensors::SensedPart part, std::uint32_t cap,
                          sim::sensors::FaultKind kind) {
  SensingVariant v = estimated(std::move(name));
  v.measured.faults.push_back({0, cap, part, kind, 5.0});
  return v;
}

}  // namespace

std::vector<sim::geometry::Vec3> beacon_ring(double centre_x_m, double centre_y_m,
                                             double radius_m) {
  std::vector<sim::geometry::Vec3> ring;
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4.0;
    ring.push_back({centre_x_m + radius_m * std::cos(a), centre_y_m + radius_m * std::sin(a), 2.0});
  }
  return ring;
}

std::vector<SensingVariant> sensing_variants() {
  std::vector<SensingVariant> out;
  SensingVariant truth = estimated("truth");
  truth.truth = true;
  out.push_back(truth);
  SensingVariant sampled = estimated("truth_sampled");
  sampled.sampled_truth = true;
  out.push_back(sampled);
  out.push_back(estimated("estimated"));
  SensingVariant no_switches = estimated("no_switches");
  no_switches.use_contact_switches = false;
  out.push_back(no_switches);
  SensingVariant beacons = estimated("beacons");
  beacons.measured.beacons = beacons.expected.beacons = beacon_ring(0.0, 0.0, 30.0);
  out.push_back(beacons);
  out.push_back(
      with_fault("imu_dead", sim::sensors::SensedPart::imu, 0, sim::sensors::FaultKind::dead));
  out.push_back(with_fault("switch_stuck", sim::sensors::SensedPart::contact, 1,
                           sim::sensors::FaultKind::stuck));
  SensingVariant drops = estimated("drops");
  drops.measured.drop_probability = 0.10;
  out.push_back(drops);
  SensingVariant lost = beacons;
  lost.name = "beacon_lost";
  lost.measured.beacons[0].z = 1e6;  // out of every end cap's range: it never answers
  out.push_back(lost);
  return out;
}

std::vector<SensingVariant> sensing_variants_named(const std::vector<std::string>& names) {
  const std::vector<SensingVariant> all = sensing_variants();
  if (names.empty()) return all;
  std::vector<SensingVariant> out;
  for (const std::string& name : names) {
    bool found = false;
    for (const SensingVariant& v : all) {
      if (v.name == name) {
        out.push_back(v);
        found = true;
      }
    }
    if (!found) {
      std::string known;
      for (const SensingVariant& v : all) known += (known.empty() ? "" : ", ") + v.name;
      throw std::invalid_argument("no sensing variant '" + name + "' (known: " + known + ")");
    }
  }
  return out;
}

}  // namespace icosa::components::sensing::headless
