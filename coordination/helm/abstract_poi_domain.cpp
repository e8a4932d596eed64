#include "coordination/helm/abstract_poi_domain.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace icosa::coordination::helm {

double AbstractPoiSpec::diagonal() const { return std::hypot(width, height); }

namespace {

sim::abstract::AbstractWorldSpec world_spec(const AbstractPoiSpec& spec) {
  if (spec.robots == 0) throw std::invalid_argument("rolling POI domain: no robots");
  if (spec.steps < 1) throw std::invalid_argument("rolling POI domain: steps must be >= 1");
  if (!(spec.turn_rad >= 0.0) || !(spec.start_radius >= 0.0) || !(spec.density_radius > 0.0)) {
    throw std::invalid_argument(
        "rolling POI domain: negative turn, start radius or density radius");
  }
  sim::abstract::AbstractWorldSpec w;
  w.width_m = spec.width;
  w.height_m = spec.height;
  w.speed_m_s = spec.speed;
  w.speed_by_heading_m_s = spec.speed_by_heading;  // steps are 1 s
  w.max_turn_rad = spec.turn_rad;
  w.step_s = 1.0;
  w.robots.assign(spec.robots, sim::abstract::AbstractRobot{spec.width / 2, spec.height / 2, 0.0});
  return w;
}

}  // namespace

AbstractPoiDomain::AbstractPoiDomain(const AbstractPoiSpec& spec, std::vector<domains::Poi> pois)
    : spec_(spec), field_(std::move(pois), spec.beta), world_(world_spec(spec)) {
  positions_.resize(spec_.robots);
  sync_positions();
}

void AbstractPoiDomain::sync_positions() {
  const auto robots = world_.robots();
  positions_.resize(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) positions_[i] = {robots[i].x_m, robots[i].y_m};
}

void AbstractPoiDomain::reset(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<sim::abstract::AbstractRobot> robots(spec_.robots);
  const double cx = spec_.width / 2;
  const double cy = spec_.height / 2;
  for (auto& r : robots) {
    // Uniform in the disc: radius sqrt(u) * R.
    const double radius = spec_.start_radius * std::sqrt(unit(rng));
    const double at = 2.0 * std::numbers::pi * unit(rng);
    r.x_m = std::clamp(cx + radius * std::cos(at), 0.0, spec_.width);
    r.y_m = std::clamp(cy + radius * std::sin(at), 0.0, spec_.height);
    r.heading_rad = std::numbers::pi * (2.0 * unit(rng) - 1.0);
  }
  reset(std::move(robots));
}

void AbstractPoiDomain::reset(std::vector<sim::abstract::AbstractRobot> robots) {
  world_.reset(std::move(robots));
  step_ = 0;
  sync_positions();
}

void AbstractPoiDomain::act(std::size_t robot, int action) {
  world_.set_turn(robot, action == kTurnLeft    ? spec_.turn_rad
                         : action == kTurnRight ? -spec_.turn_rad
                                                : 0.0);
}

void AbstractPoiDomain::step() {
  world_.step();
  ++step_;
  sync_positions();
}

std::vector<domains::Poi> make_abstract_pois(const AbstractPoiSpec& spec, std::uint64_t seed) {
  if (!spec.positions.empty()) return spec.positions;
  return make_poi_layout(spec.layout, spec.pois, spec.width, spec.height, seed);
}

}  // namespace icosa::coordination::helm
