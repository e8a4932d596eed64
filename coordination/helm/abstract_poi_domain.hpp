#pragma once

// The rolling-robot POI domain of section 6.2.2: robots roll at a fixed speed on the
// low-fidelity AbstractWorld and choose one of three actions every step, turn left, go
// straight or turn right by a fixed angle; episodes last `steps` steps (300); the POIs come
// from a PoiLayout and stay put during a run; every episode starts the robots uniformly in a
// disc of radius start_radius around the field centre with uniformly random headings.
// Observation of the POIs is eq. 6.1 with observation distance beta.

#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "coordination/domains/poi_field.hpp"
#include "coordination/domains/poi_layout.hpp"
#include "sim/abstract/abstract_world.hpp"

namespace icosa::coordination::helm {

struct AbstractPoiSpec {
  double width = 50.0, height = 50.0;  // metres
  std::size_t robots = 4;
  std::size_t pois = 4;
  domains::PoiLayout layout = domains::PoiLayout::corners;
  std::vector<domains::Poi>
      positions;       // when given: these POIs, not the layout (pois = their count)
  double beta = 10.0;  // observation distance (eq. 6.1), metres
  double speed = 1.0;  // metres per step
  // Calibrated to a real gait (empty: `speed` everywhere): metres per step when heading at
  // k * 360 / n degrees from +x (sim::abstract::AbstractWorldSpec::speed_by_heading_m_s).
  std::vector<double> speed_by_heading;
  double turn_rad = 0.5;         // the fixed turn of the left / right actions
  int steps = 300;               // steps per episode
  double start_radius = 5.0;     // robots start within this distance of the centre
  double density_radius = 10.0;  // HELM: "other robots around the POI" within this radius

  double diagonal() const;
};

enum AbstractAction : int { kTurnLeft = 0, kStraight = 1, kTurnRight = 2 };
constexpr int kAbstractActions = 3;

class AbstractPoiDomain {
 public:
  // Throws std::invalid_argument for a bad spec (no robots, non-positive sizes, ...).
  AbstractPoiDomain(const AbstractPoiSpec& spec, std::vector<domains::Poi> pois);

  const AbstractPoiSpec& spec() const { return spec_; }
  const domains::PoiField& field() const { return field_; }
  std::span<const domains::Poi> pois() const { return field_.pois(); }
  std::span<const sim::abstract::AbstractRobot> robots() const { return world_.robots(); }
  // Robot positions as the rewards take them (updated by reset() and step()).
  std::span<const domains::Vec2> positions() const { return positions_; }
  int step_index() const { return step_; }

  // Starts an episode: robots near the centre with random headings.
  void reset(std::mt19937_64& rng);
  // Starts an episode from given robots (tests, evaluation of hand-made scenes).
  void reset(std::vector<sim::abstract::AbstractRobot> robots);
  // The action of robot i for the next step.
  void act(std::size_t robot, int action);
  void step();

  double global_reward() const { return field_.global_reward(positions_); }
  std::size_t pois_observed() const { return field_.pois_observed(positions_); }
  // Robots that add nothing to G (PoiField::redundant_agents).
  std::size_t redundant_robots() const { return field_.redundant_agents(positions_); }

 private:
  void sync_positions();

  AbstractPoiSpec spec_;
  domains::PoiField field_;
  sim::abstract::AbstractWorld world_;
  std::vector<domains::Vec2> positions_;
  int step_ = 0;
};

// The POIs of one run (deterministic in seed).
std::vector<domains::Poi> make_abstract_pois(const AbstractPoiSpec& spec, std::uint64_t seed);

}  // namespace icosa::coordination::helm
