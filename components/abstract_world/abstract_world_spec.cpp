#include "components/abstract_world/abstract_world_spec.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "components/runtime/robot_ids_parameter.hpp"

namespace icosa::components::abstract_world {
namespace {

using sim::abstract::AbstractRobot;
using sim::abstract::AbstractWorldSpec;

// The field and how robots move on it.
void read_field(runtime::Parameters& params, AbstractWorldSpec& spec) {
  spec.width_m = params.get_in_range("width_m", 50.0, 1e-3, 1e6);
  spec.height_m = params.get_in_range("height_m", 50.0, 1e-3, 1e6);
  spec.speed_m_s = params.get_in_range("speed_m_s", 1.0, 0.0, 1e3);
  spec.speed_by_heading_m_s = params.get<std::vector<double>>("speed_by_heading_m_s", {});
  for (const double v : spec.speed_by_heading_m_s) {
    if (!(v >= 0.0 && v <= 1e3)) {
      params.field("speed_by_heading_m_s").fail("speeds must lie in [0, 1000] m/s");
    }
  }
  spec.max_turn_rad = params.get_in_range("max_turn_rad", 0.1, 0.0, std::numbers::pi);
  spec.step_s = params.get_in_range("step_s", 0.1, 1e-4, 100.0);
}

// placement: centre: on a circle of spread_m about the field's centre, facing outward.
void place_on_circle(runtime::Parameters& params, int count, double spread,
                     AbstractWorldSpec& spec) {
  const double cx = 0.5 * spec.width_m;
  const double cy = 0.5 * spec.height_m;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * std::numbers::pi * i / count;
    AbstractRobot robot{cx + spread * std::cos(a), cy + spread * std::sin(a),
                        sim::abstract::wrap_angle(a)};
    if (robot.x_m < 0 || robot.x_m > spec.width_m || robot.y_m < 0 || robot.y_m > spec.height_m) {
      params.field("spread_m").fail("puts robots outside the field");
    }
    spec.robots.push_back(robot);
  }
}

// placement: random: uniform positions and headings.
void place_at_random(int count, std::int64_t seed, AbstractWorldSpec& spec) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  std::uniform_real_distribution<double> x(0.0, spec.width_m), y(0.0, spec.height_m);
  std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
  for (int i = 0; i < count; ++i) {
    const double px = x(rng);
    const double py = y(rng);
    spec.robots.push_back(AbstractRobot{px, py, heading(rng)});
  }
}

// placement: explicit: start_positions_m and start_headings_rad (default 0).
void place_explicitly(runtime::Parameters& params, int count, const std::vector<double>& positions,
                      const std::vector<double>& headings, AbstractWorldSpec& spec) {
  const auto field = params.field("start_positions_m");
  if (positions.size() != 2 * static_cast<std::size_t>(count)) {
    field.fail("gives " + std::to_string(positions.size()) + " numbers; " + std::to_string(count) +
               " robots need " + std::to_string(2 * count) + " (x0, y0, x1, y1, ...)");
  }
  if (!headings.empty() && headings.size() != static_cast<std::size_t>(count)) {
    params.field("start_headings_rad").fail("needs one heading per robot");
  }
  for (int i = 0; i < count; ++i) {
    const double px = positions[2 * i];
    const double py = positions[2 * i + 1];
    if (px < 0 || px > spec.width_m || py < 0 || py > spec.height_m) {
      field.fail("robot " + std::to_string(i) + " at (" + std::to_string(px) + ", " +
                 std::to_string(py) + ") is outside the field");
    }
    spec.robots.push_back(AbstractRobot{px, py, headings.empty() ? 0.0 : headings[i]});
  }
}

}  // namespace

AbstractWorldSpec read_abstract_world_spec(runtime::Parameters& params) {
  AbstractWorldSpec spec;
  read_field(params, spec);
  const auto ids = runtime::read_robot_ids(params);
  const int count = params.get<int>("robot_count", ids.empty() ? 4 : static_cast<int>(ids.size()));
  if (count < 0 || count > 10000) {
    params.field("robot_count").fail("must lie in [0, 10000]");
  }
  const auto placement = params.get<std::string>("placement", "centre");
  const double spread = params.get_in_range("spread_m", 2.0, 0.0, 1e6);
  const auto seed = params.get<std::int64_t>("seed", 1);
  const auto positions = params.get<std::vector<double>>("start_positions_m", {});
  const auto headings = params.get<std::vector<double>>("start_headings_rad", {});
  if (placement == "centre" || placement == "center") {
    place_on_circle(params, count, spread, spec);
  } else if (placement == "random") {
    place_at_random(count, seed, spec);
  } else if (placement == "explicit") {
    place_explicitly(params, count, positions, headings, spec);
  } else {
    params.field("placement")
        .fail("unknown placement '" + placement + "' (known: centre, random, explicit)");
  }
  if (placement != "explicit" && (!positions.empty() || !headings.empty())) {
    params.field(positions.empty() ? "start_headings_rad" : "start_positions_m")
        .fail("is only read with placement: explicit");
  }
  return spec;
}

}  // namespace icosa::components::abstract_world
