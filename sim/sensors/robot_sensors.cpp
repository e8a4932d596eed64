#include "sim/sensors/robot_sensors.hpp"

#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/sensors/end_cap_sensors.hpp"
#include "sim/sensors/mounting.hpp"
#include "sim/sensors/rate_gate.hpp"
#include "sim/world/world.hpp"

namespace icosa::sim::sensors {
namespace detail {

// Samples in flight: due `latency` after they were measured, in the order measured.
template <class Sample>
class InFlight {
 public:
  void push(double due_s, Sample sample) { queue_.push_back({due_s, std::move(sample)}); }
  // A nanosecond's grace: a due time and the world's time are sums of different steps.
  std::vector<Sample> take(double now_s) {
    std::vector<Sample> out;
    while (!queue_.empty() && queue_.front().first <= now_s + 1e-9) {
      out.push_back(std::move(queue_.front().second));
      queue_.pop_front();
    }
    return out;
  }

 private:
  std::deque<std::pair<double, Sample>> queue_;
};

}  // namespace detail

struct RobotSensors::Impl {
  SensorSpec spec;
  std::vector<EndCapSensors> end_caps;
  RateGate battery_gate;
  RateGate range_gate;
  std::optional<double> last_time_s;
  detail::InFlight<EndCapSample> samples;
  detail::InFlight<BatterySample> batteries;
  detail::InFlight<BeaconRangeSample> ranges;

  Impl(const model::TensegrityModel& model, const SensorSpec& sensor_spec, std::uint64_t seed)
      : spec(sensor_spec),
        battery_gate(spec.battery.rate_hz, false),  // a report needs a period behind it
        range_gate(spec.beacon_range.rate_hz, true) {
    const std::vector<std::array<int, 2>> carried = carried_cables(model);
    end_caps.reserve(model.nodes.size());
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
      end_caps.emplace_back(model, static_cast<int>(n), carried[n], spec, seed);
    }
  }

  void measure(const world::World& world, std::size_t robot);
};

void RobotSensors::Impl::measure(const world::World& world, std::size_t robot) {
  const world::WorldSpec& world_spec = world.spec();
  if (world_spec.robots.at(robot).model.nodes.size() != end_caps.size()) {
    throw std::invalid_argument("robot " + std::to_string(robot) +
                                " is not the model these sensors were built for");
  }
  const world::RobotReading reading = world.read(robot);
  const std::vector<world::RodState> rods = world.rods(robot);
  EndCapInputs in;
  in.time_s = world.time_s();
  in.dt_s = last_time_s ? in.time_s - *last_time_s : 0.0;
  in.reading = &reading;
  in.gravity_m_s2 = {0.0, 0.0, world_spec.gravity ? -world_spec.gravity_m_s2 : 0.0};
  last_time_s = in.time_s;
  const double due = in.time_s + spec.latency_s;
  const bool report_battery = battery_gate.due(in.time_s);
  const bool report_ranges = !spec.beacons.empty() && range_gate.due(in.time_s);
  for (EndCapSensors& cap : end_caps) {
    in.rod = &rods.at(cap.mount().rod);
    in.faults = active_faults(spec.faults, robot, cap.node(), in.time_s);
    EndCapSample sample = cap.measure(in);
    if (!cap.drop(Channel::sample_drops)) samples.push(due, std::move(sample));
    cap.battery().add(in.time_s, end_cap_power_w(spec.battery, spec.spool_radius_m, reading.muscles,
                                                 cap.cables()));
    if (report_battery) {
      BatterySample report = cap.battery().report(cap.node());
      if (!cap.drop(Channel::battery_drops)) batteries.push(due, report);
    }
    if (report_ranges) {
      BeaconRangeSample report = cap.measure_ranges(in, spec.beacons);
      if (!cap.drop(Channel::range_drops)) ranges.push(due, std::move(report));
    }
  }
}

RobotSensors::RobotSensors(const model::TensegrityModel& model, const SensorSpec& spec,
                           std::uint64_t seed)
    : impl_(std::make_unique<Impl>(model, spec, seed)) {}
RobotSensors::~RobotSensors() = default;
RobotSensors::RobotSensors(RobotSensors&&) noexcept = default;
RobotSensors& RobotSensors::operator=(RobotSensors&&) noexcept = default;

void RobotSensors::measure(const world::World& world, std::size_t robot) {
  impl_->measure(world, robot);
}
std::vector<EndCapSample> RobotSensors::take_end_caps(double now_s) {
  return impl_->samples.take(now_s);
}
std::vector<BatterySample> RobotSensors::take_batteries(double now_s) {
  return impl_->batteries.take(now_s);
}
std::vector<BeaconRangeSample> RobotSensors::take_beacon_ranges(double now_s) {
  return impl_->ranges.take(now_s);
}

}  // namespace icosa::sim::sensors
