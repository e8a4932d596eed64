#include "sim/sensors/sensor_file.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "sim/config/enum_names.hpp"

namespace icosa::sim::sensors {
namespace {

constexpr double kHuge = std::numeric_limits<double>::max();

constexpr config::EnumNames<SensedPart, 9> kPartNames{"sensor",
                                                      {{SensedPart::imu, "imu"},
                                                       {SensedPart::accelerometer, "accelerometer"},
                                                       {SensedPart::gyroscope, "gyroscope"},
                                                       {SensedPart::magnetometer, "magnetometer"},
                                                       {SensedPart::tension0, "tension0"},
                                                       {SensedPart::tension1, "tension1"},
                                                       {SensedPart::motor0, "motor0"},
                                                       {SensedPart::motor1, "motor1"},
                                                       {SensedPart::contact, "contact"}}};
constexpr config::EnumNames<FaultKind, 2> kFaultKindNames{
    "fault kind", {{FaultKind::dead, "dead"}, {FaultKind::stuck, "stuck"}}};

// `parent.key` within [min, max] (a finite number) into `value`; unchanged when absent.
void read_number(const config::YamlField& parent, const char* key, double min, double max,
                 double& value) {
  const config::YamlField field = parent.child(key);
  if (!field.defined()) return;
  const double read = field.as<double>();
  if (!(std::isfinite(read) && read >= min && read <= max)) {
    std::ostringstream range;
    range << "must be a number in [" << min << ", " << max << "], got " << read;
    field.fail(range.str());
  }
  value = read;
}

geometry::Vec3 read_vec3(const config::YamlField& field) {
  const auto xyz = field.as<std::vector<double>>();
  if (xyz.size() != 3) field.fail("expected [x, y, z]");
  for (const double v : xyz) {
    if (!std::isfinite(v)) field.fail("expected finite numbers [x, y, z]");
  }
  return {xyz[0], xyz[1], xyz[2]};
}

// The keys of a channel, on a map that may hold `extra` keys besides.
void read_channel_keys(const config::YamlField& field, ChannelNoise& noise) {
  read_number(field, "white_sigma", 0.0, kHuge, noise.white_sigma);
  read_number(field, "bias_sigma", 0.0, kHuge, noise.bias_sigma);
  read_number(field, "bias_drift_sigma", 0.0, kHuge, noise.bias_drift_sigma);
  read_number(field, "quantum", 0.0, kHuge, noise.quantum);
}

void read_channel(const config::YamlField& parent, const char* key, ChannelNoise& noise) {
  const config::YamlField field = parent.child(key);
  if (!field.defined()) return;
  field.expect_map();
  field.expect_keys({"white_sigma", "bias_sigma", "bias_drift_sigma", "quantum"});
  read_channel_keys(field, noise);
}

std::uint64_t read_index(const config::YamlField& entry, const char* key, std::int64_t max) {
  const config::YamlField field = entry.child(key);
  if (!field.defined()) entry.fail(std::string("missing '") + key + ":'");
  const auto value = field.as<std::int64_t>();
  if (value < 0 || value > max) {
    field.fail("must be 0-" + std::to_string(max) + ", got " + std::to_string(value));
  }
  return static_cast<std::uint64_t>(value);
}

template <class Enum, std::size_t N>
Enum read_name(const config::YamlField& entry, const char* key,
               const config::EnumNames<Enum, N>& names) {
  const config::YamlField field = entry.child(key);
  if (!field.defined()) entry.fail(std::string("missing '") + key + ":'");
  try {
    return names.parse(field.as<std::string>());
  } catch (const std::invalid_argument& error) {
    field.fail(error.what());
  }
}

SensorFault read_fault(const config::YamlField& entry) {
  entry.expect_map();
  entry.expect_keys({"robot", "end_cap", "sensor", "kind", "from_s"});
  SensorFault fault;
  fault.robot = static_cast<std::size_t>(read_index(entry, "robot", 1'000'000));
  fault.end_cap = static_cast<std::uint32_t>(read_index(entry, "end_cap", 1'000'000));
  fault.part = read_name(entry, "sensor", kPartNames);
  fault.kind = read_name(entry, "kind", kFaultKindNames);
  read_number(entry, "from_s", 0.0, kHuge, fault.from_s);
  return fault;
}

}  // namespace

namespace {

void read_battery(const config::YamlField& field, BatterySpec& battery) {
  if (!field.defined()) return;
  field.expect_map();
  field.expect_keys(
      {"capacity_wh", "drive_efficiency", "holding_loss_w_per_n_m2", "idle_w", "rate_hz"});
  read_number(field, "capacity_wh", 1e-6, kHuge, battery.capacity_wh);
  read_number(field, "drive_efficiency", 1e-3, 1.0, battery.drive_efficiency);
  read_number(field, "holding_loss_w_per_n_m2", 0.0, kHuge, battery.holding_loss_w_per_n_m2);
  read_number(field, "idle_w", 0.0, kHuge, battery.idle_w);
  read_number(field, "rate_hz", 1e-6, 1e6, battery.rate_hz);
}

void read_beacons(const config::YamlField& root, SensorSpec& spec) {
  if (const auto list = root.child("beacons"); list.defined()) {
    list.expect_sequence();
    for (std::size_t i = 0; i < list.size(); ++i) spec.beacons.push_back(read_vec3(list.item(i)));
  }
  const config::YamlField range = root.child("beacon_range");
  if (!range.defined()) return;
  range.expect_map();
  range.expect_keys(
      {"white_sigma", "bias_sigma", "bias_drift_sigma", "quantum", "rate_hz", "max_range_m"});
  read_channel_keys(range, spec.beacon_range.noise);
  read_number(range, "rate_hz", 1e-6, 1e6, spec.beacon_range.rate_hz);
  read_number(range, "max_range_m", 0.0, kHuge, spec.beacon_range.max_range_m);
}

void read_top_level(const config::YamlField& root, SensorSpec& spec) {
  read_number(root, "rate_hz", 1e-3, 1e6, spec.rate_hz);
  read_number(root, "latency_s", 0.0, 3600.0, spec.latency_s);
  read_number(root, "drop_probability", 0.0, 1.0, spec.drop_probability);
  read_number(root, "spool_radius_m", 1e-6, 10.0, spec.spool_radius_m);
  if (const auto seed = root.child("seed"); seed.defined()) {
    const auto value = seed.as<std::int64_t>();
    if (value < 0) seed.fail("must not be negative");
    spec.seed = static_cast<std::uint64_t>(value);
  }
  if (const auto field = root.child("magnetic_field_ut"); field.defined()) {
    spec.magnetic_field_ut = read_vec3(field);
  }
  if (const auto contact = root.child("contact"); contact.defined()) {
    contact.expect_map();
    contact.expect_keys({"threshold_n"});
    read_number(contact, "threshold_n", 0.0, kHuge, spec.contact.threshold_n);
  }
}

}  // namespace

SensorSpec read_sensor_spec(const config::YamlField& sensors) {
  SensorSpec spec;
  if (!sensors.defined()) return spec;
  sensors.expect_map();
  sensors.expect_keys({"rate_hz", "latency_s", "drop_probability", "seed", "magnetic_field_ut",
                       "accelerometer", "gyroscope", "magnetometer", "tension", "encoder", "torque",
                       "spool_radius_m", "contact", "battery", "beacons", "beacon_range",
                       "faults"});
  read_top_level(sensors, spec);
  read_channel(sensors, "accelerometer", spec.accelerometer);
  read_channel(sensors, "gyroscope", spec.gyroscope);
  read_channel(sensors, "magnetometer", spec.magnetometer);
  read_channel(sensors, "tension", spec.tension);
  read_channel(sensors, "encoder", spec.encoder);
  read_channel(sensors, "torque", spec.torque);
  read_battery(sensors.child("battery"), spec.battery);
  read_beacons(sensors, spec);
  if (const auto faults = sensors.child("faults"); faults.defined()) {
    faults.expect_sequence();
    for (std::size_t i = 0; i < faults.size(); ++i)
      spec.faults.push_back(read_fault(faults.item(i)));
  }
  return spec;
}

SensorSpec load_sensor_spec(const std::filesystem::path& world_file) {
  return read_sensor_spec(config::YamlField::load_file(world_file).child("sensors"));
}

}  // namespace icosa::sim::sensors
