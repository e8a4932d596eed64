// How far one fixed open-loop signal moves the robot with its cables undamped, at the
// preset's damping and at twice it (issue 9; docs/sim.md, "Cable damping and distance").
// The signal: every muscle follows a square wave between the motor's lower rest length + 0.1
// and its upper one, period --period-s, each muscle at its own fixed phase. Plain program:
// one episode per damping value, results on stdout and optionally as JSON.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/model/tensegrity_model.hpp"
#include "sim/world/episode.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/world.hpp"

namespace {

using namespace icosa::sim::world;
using namespace icosa::sim::model;
using namespace icosa::sim::geometry;

// Muscle i's phase in signal `signal`: a fixed spread over the period (a multiplicative
// hash; no std:: distribution, so every standard library gives the same signals).
double phase_of(std::size_t i, unsigned signal) {
  return static_cast<double>((i * 2654435761u + signal * 40503u) % 1000u) / 1000.0;
}

ControlFunction square_waves(const MotorSpec& motor, double period_s, unsigned signal) {
  return [motor, period_s, signal](const RobotReading& now, std::vector<double>& targets,
                                   std::uint32_t& mask) {
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const double phase = std::fmod(now.time_s / period_s + phase_of(i, signal), 1.0);
      targets[i] = phase < 0.5 ? motor.min_rest_length_m + 0.1 : motor.max_rest_length_m;
    }
    mask = 0xFFFFFFu;
  };
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Distance fixed open-loop signals move the robot at cable damping 0, the "
      "preset's, and twice the preset's (* marks an infeasible episode)"};
  std::string preset = "superball";
  double seconds = 20.0, period_s = 1.0;
  unsigned signals = 5;
  std::string out;
  app.add_option("--model", preset, "Robot model preset")->capture_default_str();
  app.add_option("--seconds", seconds, "Episode length")->capture_default_str();
  app.add_option("--period-s", period_s, "Period of the square waves")->capture_default_str();
  app.add_option("--signals", signals, "Signals (phase patterns 1..N), each at every damping")
      ->capture_default_str();
  app.add_option("--out", out, "Also write the results to this JSON file");
  CLI11_PARSE(app, argc, argv);
  const TensegrityModel base = load_model_preset(preset);
  const double preset_damping = base.muscles.front().damping_n_s_m;
  nlohmann::json rows = nlohmann::json::array();
  for (const double factor : {0.0, 1.0, 2.0}) {
    icosa::sim::model::TensegrityModel model = base;
    for (auto& muscle : model.muscles) muscle.damping_n_s_m = factor * preset_damping;
    icosa::sim::world::WorldSpec spec;
    const std::size_t face = icosa::sim::world::first_equilateral_face(model);
    spec.robots.push_back(icosa::sim::world::RobotPlacement{model, Vec3{0.0, 0.0, 0.7},
                                                            face_down_orientation(model, face)});
    icosa::sim::world::World world(spec);
    const EpisodeSpec episode = episode_of(world, seconds, 0.1);
    double sum = 0.0;
    nlohmann::json distances = nlohmann::json::array();
    fmt::print("damping {:5.1f} N s/m ({:.0f} x preset):", factor * preset_damping, factor);
    for (unsigned signal = 1; signal <= signals; ++signal) {
      world.reset();
      icosa::sim::world::FunctionController controller(square_waves(model.motor, period_s, signal),
                                                       model.muscles.size());
      icosa::sim::world::Controller* const controllers[] = {&controller};
      const EpisodeOutcome r = run_episode(world, controllers, episode).at(0);
      fmt::print(" {:.3f}{}", r.distance_m, r.infeasible ? "*" : "");
      sum += r.distance_m;
      distances.push_back(r.distance_m);
    }
    fmt::print("  mean {:.3f} m in {:.0f} s\n", sum / signals, seconds);
    rows.push_back({{"damping_n_s_m", factor * preset_damping},
                    {"distances_m", distances},
                    {"mean_distance_m", sum / signals}});
  }
  if (!out.empty()) std::ofstream(out) << nlohmann::json{{"model", preset}, {"rows", rows}}.dump(2);
  return 0;
}
