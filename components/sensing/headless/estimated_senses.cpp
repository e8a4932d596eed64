#include "components/sensing/headless/estimated_senses.hpp"

#include <algorithm>
#include <cmath>

#include "components/sensing/headless/estimator_setup.hpp"
#include "sim/world/world.hpp"

namespace icosa::components::sensing::headless {
namespace {

// A face the truth has rested on this long counts as settled (a flop takes about a second;
// the estimate may lag the landing by a few samples).
constexpr double kSettleS = 0.3;

estimation::StateEstimator make_estimator(const sim::world::World& world,
                                          const sim::sensors::SensorSpec& sensors,
                                          bool use_contact_switches) {
  const sim::world::WorldSpec& spec = world.spec();
  const sim::world::RobotPlacement& robot = spec.robots.at(0);
  const EstimatorSetup setup =
      estimator_setup(robot.model, sensors, robot.position_m.x, robot.position_m.y,
                      use_contact_switches, spec.gravity ? spec.gravity_m_s2 : 0.0);
  return estimation::StateEstimator(setup.model, setup.mountings, setup.config, setup.initial);
}

double angle_between(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const double dot = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2.0 * std::acos(std::min(1.0, dot));
}

}  // namespace

EstimatedSenses::EstimatedSenses(const sim::world::World& world,
                                 const sim::sensors::SensorSpec& measured,
                                 const sim::sensors::SensorSpec& expected, std::uint64_t seed,
                                 bool use_contact_switches, double accuracy_period_s)
    : sensors_(world.spec().robots.at(0).model, measured, seed),
      estimator_(make_estimator(world, expected, use_contact_switches)),
      every_steps_(std::max(1L, std::lround(1.0 / (measured.rate_hz * world.spec().step_s)))),
      accuracy_every_steps_(std::max(1L, std::lround(accuracy_period_s / world.spec().step_s))) {}

void EstimatedSenses::observe(const sim::world::World& world, long steps_done) {
  if (steps_done % every_steps_ == 0) {
    sensors_.measure(world, 0);
    for (const auto& sample : sensors_.take_end_caps(world.time_s())) {
      estimator_.add(sample);
      heard_ = true;
    }
    for (const auto& sample : sensors_.take_beacon_ranges(world.time_s())) estimator_.add(sample);
  }
  // Scored once samples arrive: before the first (they are due a latency after they are
  // measured) the estimate knows nothing yet and says so (its covariance).
  if (heard_ && steps_done % accuracy_every_steps_ == 0) record(world);
}

void EstimatedSenses::record(const sim::world::World& world) {
  const sim::world::RobotReading truth = world.read(0);
  const estimation::RobotEstimate estimate = estimator_.estimate_at(truth.time_s);
  if (last_true_m_) {
    rolled_m_ += std::hypot(truth.centre_of_mass_m.x - last_true_m_->x,
                            truth.centre_of_mass_m.y - last_true_m_->y);
  }
  last_true_m_ = truth.centre_of_mass_m;
  if (truth.base_face != face_) {
    face_ = truth.base_face;
    face_since_s_ = truth.time_s;
  }
  AccuracySample s;
  s.time_s = truth.time_s;
  s.settled = face_ >= 0 && truth.time_s - face_since_s_ >= kSettleS;
  s.base_face_right = s.settled && estimate.base_face == face_;
  s.orientation_error_rad = angle_between(estimate.orientation, truth.orientation);
  s.position_error_m = std::hypot(estimate.position_m.x - truth.centre_of_mass_m.x,
                                  estimate.position_m.y - truth.centre_of_mass_m.y);
  s.rolled_m = rolled_m_;
  s.true_position_m = truth.centre_of_mass_m;
  s.estimated_position_m = estimate.position_m;
  samples_.push_back(s);
}

coordination::locomotion::flop_roll::FlopRollSensing EstimatedSenses::sense(
    const sim::world::ControlInstant& now) {
  const estimation::RobotEstimate estimate = estimator_.estimate_at(now.time_s());
  coordination::locomotion::flop_roll::FlopRollSensing sensing;
  sensing.node_in_contact.assign(estimate.node_in_contact.begin(), estimate.node_in_contact.end());
  sensing.orientation = estimate.orientation;
  sensing.position_m = estimate.position_m;
  sensing.leaning = estimate.leaning;
  // The motors' encoders: what its own motors report (here exactly), as muscle_state carries
  // them over DDS; a robot that stops holds them.
  for (const auto& muscle : now.reading().muscles) {
    sensing.rest_lengths_m.push_back(muscle.rest_length_m);
  }
  return sensing;
}

}  // namespace icosa::components::sensing::headless
