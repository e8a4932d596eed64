// Simulation speed in robot-seconds per wall-second: our Simbody world (sim::World) against
// MuJoCo 2.2 simulating the same robots, built from the same TensegrityModel, at the same 1 ms
// fixed step, on one thread and on all cores (independent worlds on std::threads). Engines
// alternate within every round so that machine noise hits both alike. MuJoCo is a benchmark
// peer only; nothing outside bench/ links it. Results and method: docs/benchmarks.md.

#include <fmt/core.h>
#include <mujoco/mujoco.h>
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <latch>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench/bench_support.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/config/config_error.hpp"
#include "sim/model/tensegrity_model.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/world.hpp"

namespace icosa::bench {
namespace {

using SteadyClock = std::chrono::steady_clock;
using Quaternion = std::array<double, 4>;
using sim::Vec3;

constexpr double kStepS = 0.001;
// Centre height, as `icosa sim`: the base face's end caps start 14 mm into the floor, so the
// robot pops up and settles on that face within about a second (both engines alike).
constexpr double kStartHeightM = 0.7;
constexpr double kGridSpacingM = 5.0;
constexpr double kGravity = 9.81;

struct Options {
  double seconds = 3.0;
  int rounds = 5;
  int threads = 0;  // 0: std::thread::hardware_concurrency()
  std::vector<int> robots{1, 24};
  std::string model = "superball";
  std::size_t face = 0;
  std::string out;
  std::string mjcf_out;
};

// icosa: independent sim::Worlds, one per thread. icosa_pool: one sim::World holding every
// robot with WorldSpec::threads = T (its own shards and step pool, what `threads: T` gives).
// mujoco_split: MuJoCo with one 1-robot mjData per robot (see MujocoRunner).
enum class Engine { icosa, mujoco, mujoco_split, icosa_pool };
constexpr std::size_t kEngines = 4;
const char* to_string(Engine engine) {
  switch (engine) {
    case Engine::icosa:
      return "icosa";
    case Engine::mujoco:
      return "mujoco";
    case Engine::mujoco_split:
      return "mujoco_split";
    case Engine::icosa_pool:
      return "icosa_pool";
  }
  return "?";
}

// One row of the results: `robots` robots in total, on `threads` threads.
struct Config {
  int robots = 1;
  int threads = 1;
  // Robots in each thread's world. Fewer robots than threads: every thread gets `robots`
  // (the 1-robot case on 2 cores is 2 single-robot worlds, 2 robots in all).
  std::vector<int> per_world;
  int total_robots() const {
    int total = 0;
    for (int n : per_world) total += n;
    return total;
  }
};

Config make_config(int robots, int threads) {
  Config config{robots, threads, {}};
  if (robots < threads) {
    config.per_world.assign(static_cast<std::size_t>(threads), robots);
  } else {
    for (int t = 0; t < threads; ++t) {
      config.per_world.push_back(robots / threads + (t < robots % threads ? 1 : 0));
    }
  }
  return config;
}

// ---- placement, shared by both engines ----

Vec3 rotate(const Quaternion& q, const Vec3& v) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  // v + 2 w (u x v) + 2 u x (u x v), u the vector part
  const Vec3 c{y * v.z - z * v.y, z * v.x - x * v.z, x * v.y - y * v.x};
  const Vec3 cc{y * c.z - z * c.y, z * c.x - x * c.z, x * c.y - y * c.x};
  return {v.x + 2 * (w * c.x + cc.x), v.y + 2 * (w * c.y + cc.y), v.z + 2 * (w * c.z + cc.z)};
}

// N robots resting face down on a square grid 5 m apart (no two can touch).
std::vector<sim::RobotPlacement> grid_placements(const sim::TensegrityModel& model, int robots,
                                                 std::size_t face) {
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(robots))));
  const Quaternion orientation = sim::face_down_orientation(model, face);
  std::vector<sim::RobotPlacement> placements;
  for (int i = 0; i < robots; ++i) {
    placements.push_back(sim::RobotPlacement{
        model, Vec3{kGridSpacingM * (i % columns), kGridSpacingM * (i / columns), kStartHeightM},
        orientation});
  }
  return placements;
}

// ---- our engine ----

std::unique_ptr<sim::World> make_icosa_world(const std::vector<sim::RobotPlacement>& robots,
                                             unsigned threads) {
  sim::WorldSpec spec;
  spec.robots = robots;
  spec.step_s = kStepS;
  spec.gravity_m_s2 = kGravity;
  spec.threads = threads;
  return std::make_unique<sim::World>(std::move(spec));
}

// ---- MuJoCo: the same robots as MJCF ----

std::string num(double value) { return fmt::format("{:.17g}", value); }

// Each rod is a body at its centre with world-aligned axes (so qpos0 is the placement), a free
// joint, the uniform-cylinder inertia that sim::World uses, a capsule of the rod's radius (its
// hemispherical end caps are exactly our rod-end contact spheres) and a site at each end.
// Each enabled muscle is a spatial tendon between its two sites with a cable-only actuator:
// force = k ctrl - k l - c dl/dt, limited to [-1e6, 0] (never pushes); ctrl = rest length.
// Rods collide with the floor only (contype/conaffinity), as in sim::World.
std::string mjcf_from(const std::vector<sim::RobotPlacement>& robots) {
  std::string bodies, tendons, actuators;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const sim::TensegrityModel& model = robots[r].model;
    std::vector<Vec3> world_nodes;
    for (const Vec3& node : model.nodes) {
      const Vec3 turned = rotate(robots[r].orientation, node);
      world_nodes.push_back({turned.x + robots[r].position_m.x, turned.y + robots[r].position_m.y,
                             turned.z + robots[r].position_m.z});
    }
    for (std::size_t k = 0; k < model.rods.size(); ++k) {
      const sim::RodSpec& rod = model.rods[k];
      const Vec3& a = world_nodes[static_cast<std::size_t>(rod.node_a)];
      const Vec3& b = world_nodes[static_cast<std::size_t>(rod.node_b)];
      const Vec3 centre{(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2};
      const Vec3 ea{a.x - centre.x, a.y - centre.y, a.z - centre.z};
      const Vec3 eb{b.x - centre.x, b.y - centre.y, b.z - centre.z};
      const double length = 2 * std::sqrt(ea.x * ea.x + ea.y * ea.y + ea.z * ea.z);
      const std::array<double, 3> d{(b.x - a.x) / length, (b.y - a.y) / length,
                                    (b.z - a.z) / length};  // the rod's axis
      const double radius = rod.radius_m;
      const double axial = rod.mass_kg * radius * radius / 2;
      const double transverse = rod.mass_kg * (3 * radius * radius + length * length) / 12;
      // I = It (1 - d d^T) + Ia d d^T in the world-aligned body frame
      auto inertia = [&](int i, int j) {
        return (i == j ? transverse : 0.0) + (axial - transverse) * d[i] * d[j];
      };
      bodies += fmt::format(
          "    <body name=\"r{0}_rod{1}\" pos=\"{2} {3} {4}\">\n"
          "      <freejoint/>\n"
          "      <inertial pos=\"0 0 0\" mass=\"{5}\" fullinertia=\"{6} {7} {8} {9} {10} {11}\"/>\n"
          "      <geom type=\"capsule\" size=\"{12}\" fromto=\"{13} {14} {15} {16} {17} {18}\"/>\n"
          "      <site name=\"r{0}_n{19}\" pos=\"{13} {14} {15}\"/>\n"
          "      <site name=\"r{0}_n{20}\" pos=\"{16} {17} {18}\"/>\n"
          "    </body>\n",
          r, k, num(centre.x), num(centre.y), num(centre.z), num(rod.mass_kg), num(inertia(0, 0)),
          num(inertia(1, 1)), num(inertia(2, 2)), num(inertia(0, 1)), num(inertia(0, 2)),
          num(inertia(1, 2)), num(radius), num(ea.x), num(ea.y), num(ea.z), num(eb.x), num(eb.y),
          num(eb.z), rod.node_a, rod.node_b);
    }
    for (std::size_t i = 0; i < model.muscles.size(); ++i) {
      const sim::MuscleSpec& muscle = model.muscles[i];
      if (!muscle.enabled) continue;
      tendons += fmt::format(
          "    <spatial name=\"r{0}_m{1}\"><site site=\"r{0}_n{2}\"/><site site=\"r{0}_n{3}\"/>"
          "</spatial>\n",
          r, i, muscle.node_a, muscle.node_b);
      actuators += fmt::format(
          "    <general name=\"r{0}_m{1}\" tendon=\"r{0}_m{1}\" gainprm=\"{2}\" "
          "biastype=\"affine\" "
          "biasprm=\"0 {3} {4}\" forcelimited=\"true\" forcerange=\"-1e6 0\"/>\n",
          r, i, num(muscle.stiffness_n_m), num(-muscle.stiffness_n_m), num(-muscle.damping_n_s_m));
    }
  }
  const sim::ContactSpec& contact = robots.front().model.contact;
  // Buffers: at most 12 rod-end contacts per robot, 4 rows each (pyramidal cone, condim 3);
  // MuJoCo 2.2 preallocates for njmax (some of it njmax x njmax): 18432 rows failed to load.
  // Contact: MuJoCo's own soft-constraint model at its default solref/solimp (it has no
  // Hunt-Crossley spring to copy our 1e5 N/m into), pyramidal friction cone, mu = mu_static.
  return fmt::format(
      "<mujoco model=\"icosa_bench\">\n"
      "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      "  <option timestep=\"{0}\" integrator=\"Euler\" gravity=\"0 0 {1}\"/>\n"
      "  <size njmax=\"{2}\" nconmax=\"{3}\"/>\n"
      "  <default><geom contype=\"0\" conaffinity=\"1\" condim=\"3\" friction=\"{4} 0.005 "
      "0.0001\"/></default>\n"
      "  <worldbody>\n"
      "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"1\" conaffinity=\"0\"/>\n"
      "{5}"
      "  </worldbody>\n"
      "  <tendon>\n{6}  </tendon>\n"
      "  <actuator>\n{7}  </actuator>\n"
      "</mujoco>\n",
      num(kStepS), num(-kGravity), 64 * robots.size(), 16 * robots.size(),
      num(contact.static_friction), bodies, tendons, actuators);
}

// Loads MJCF text through MuJoCo's virtual file system (no temporary file).
mjModel* load_mjcf(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "icosa_bench.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot create the model in its virtual file system");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (model == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error);
  return model;
}

struct ModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct DataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};

// Back to the MJCF's initial poses at rest; the controls are the rest lengths, in MJCF order.
void reset_mujoco(const mjModel* model, mjData* data,
                  const std::vector<sim::RobotPlacement>& robots) {
  mj_resetData(model, data);
  int a = 0;
  for (const auto& robot : robots) {
    for (const auto& muscle : robot.model.muscles) {
      if (muscle.enabled) data->ctrl[a++] = muscle.rest_length_m;
    }
  }
}

// ---- measurement ----

// What robot 0 of the first world looks like at the end of a run: a check that both engines
// simulate a robot resting on its face, not one that fell through the floor or exploded.
struct Snapshot {
  double com_height_m = 0.0;
  int contacts = 0;
  double mean_tension_n = 0.0;
  double speed_m_s = 0.0;
};

double process_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// CPU seconds the whole machine spent busy (all cores, steal included), from /proc/stat.
double machine_busy_s() {
  std::ifstream stat("/proc/stat");
  std::string cpu;
  double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
  stat >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal;
  if (!stat) return std::nan("");
  return (user + nice + system + irq + softirq + steal) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct Timing {
  double wall_s = 0.0;
  // Our CPU time over wall time x threads: below 1 when other work took cores from the run,
  // or when our threads sat idle (icosa_pool waits at a barrier every step).
  double cpu_share = 0.0;
  // Other processes' CPU time (and steal) over wall time x all cores: what decides whether a
  // run was disturbed.
  double other_load = 0.0;
};

// All the worlds of one (engine, config), built once and reset before each run.
class Runner {
 public:
  virtual ~Runner() = default;
  // Resets every world, then steps each on its own thread for `seconds`.
  Timing run(double seconds) {
    const auto steps = static_cast<long>(std::llround(seconds / kStepS));
    const std::size_t worlds = world_count();
    for (std::size_t w = 0; w < worlds; ++w) reset(w);
    std::latch start(1);
    std::vector<std::thread> threads;
    std::atomic<bool> failed{false};
    std::string failure;
    for (std::size_t w = 0; w < worlds; ++w) {
      threads.emplace_back([&, w] {
        start.wait();
        try {
          advance(w, steps);
        } catch (const std::exception& error) {
          if (!failed.exchange(true)) failure = error.what();
        }
      });
    }
    const double cpu_before = process_cpu_s();
    const double busy_before = machine_busy_s();
    const auto began = SteadyClock::now();
    start.count_down();
    for (auto& thread : threads) thread.join();
    const double wall_s = std::chrono::duration<double>(SteadyClock::now() - began).count();
    const double own_s = process_cpu_s() - cpu_before;
    const double others_s = std::max(0.0, machine_busy_s() - busy_before - own_s);
    if (failed) throw std::runtime_error(failure);
    const double machine_cores = std::max(1u, std::thread::hardware_concurrency());
    return {wall_s, own_s / (wall_s * static_cast<double>(cores())),
            others_s / (wall_s * machine_cores)};
  }
  virtual Snapshot snapshot() = 0;

 protected:
  virtual std::size_t world_count() const = 0;
  // Threads the run keeps busy: one per world, unless a world runs threads of its own.
  virtual std::size_t cores() const { return world_count(); }
  virtual void reset(std::size_t world) = 0;
  virtual void advance(std::size_t world, long steps) = 0;
};

class IcosaRunner final : public Runner {
 public:
  // `pooled`: one World of all the robots stepping on config.threads threads by itself.
  IcosaRunner(const sim::TensegrityModel& model, const Config& config, std::size_t face,
              bool pooled)
      : threads_(static_cast<std::size_t>(config.threads)) {
    if (pooled) {
      worlds_.push_back(make_icosa_world(grid_placements(model, config.total_robots(), face),
                                         static_cast<unsigned>(config.threads)));
      return;
    }
    for (int n : config.per_world) {
      worlds_.push_back(make_icosa_world(grid_placements(model, n, face), 1));
    }
  }
  Snapshot snapshot() override {
    const sim::RobotReading reading = worlds_.front()->read(0);
    Snapshot s;
    s.com_height_m = reading.centre_of_mass_m.z;
    s.contacts = static_cast<int>(
        std::count(reading.node_in_contact.begin(), reading.node_in_contact.end(), true));
    for (const auto& muscle : reading.muscles) s.mean_tension_n += muscle.tension_n;
    s.mean_tension_n /= static_cast<double>(reading.muscles.size());
    const Vec3& v = reading.velocity_m_s;
    s.speed_m_s = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return s;
  }

 protected:
  std::size_t world_count() const override { return worlds_.size(); }
  std::size_t cores() const override { return threads_; }
  void reset(std::size_t world) override { worlds_[world]->reset(); }
  void advance(std::size_t world, long steps) override {
    worlds_[world]->advance(static_cast<double>(steps) * kStepS);
  }

 private:
  std::size_t threads_;
  std::vector<std::unique_ptr<sim::World>> worlds_;
};

class MujocoRunner final : public Runner {
 public:
  // Worlds of equal size share one mjModel (read-only while stepping); each has its own mjData.
  // With `one_robot_per_model` a thread's robots are instead as many 1-robot mjData, stepped one
  // after another: MuJoCo 2.2's costs grow faster than linearly with the model (its actuator
  // moment matrix is dense, actuators x dofs), so that is its best arrangement for many robots.
  MujocoRunner(const sim::TensegrityModel& model, const Config& config, std::size_t face,
               bool one_robot_per_model) {
    for (int n : config.per_world) {
      std::vector<Instance>& thread = threads_.emplace_back();
      for (int i = 0; i < (one_robot_per_model ? n : 1); ++i) {
        auto placements = grid_placements(model, one_robot_per_model ? 1 : n, face);
        auto& shared = models_[static_cast<int>(placements.size())];
        if (!shared) shared.reset(load_mjcf(mjcf_from(placements)));
        thread.push_back({shared.get(),
                          std::unique_ptr<mjData, DataDeleter>(mj_makeData(shared.get())),
                          std::move(placements)});
      }
    }
  }
  Snapshot snapshot() override {
    const Instance& w = threads_.front().front();
    const sim::TensegrityModel& model = w.robots.front().model;
    const int rods = static_cast<int>(model.rods.size());
    Snapshot s;
    double mass = 0.0;
    std::array<double, 3> momentum{};
    for (int b = 1; b <= rods; ++b) {  // body 0 is the world; robot 0's rods follow
      const double m = w.model->body_mass[b];
      mass += m;
      s.com_height_m += m * w.data->xipos[3 * b + 2];
      // qvel of a free joint: linear velocity first (world frame)
      const int dof = w.model->jnt_dofadr[w.model->body_jntadr[b]];
      for (int i = 0; i < 3; ++i) {
        momentum[static_cast<std::size_t>(i)] += m * w.data->qvel[dof + i];
      }
    }
    s.com_height_m /= mass;
    s.speed_m_s = std::sqrt(momentum[0] * momentum[0] + momentum[1] * momentum[1] +
                            momentum[2] * momentum[2]) /
                  mass;
    for (int c = 0; c < w.data->ncon; ++c) {
      const mjContact& contact = w.data->contact[c];
      const int geom = std::max(contact.geom1, contact.geom2);  // geom 0 is the floor
      if (geom >= 1 && geom <= rods) ++s.contacts;
    }
    int muscles = 0;
    for (std::size_t i = 0; i < model.muscles.size(); ++i) {
      if (!model.muscles[i].enabled) continue;
      s.mean_tension_n -= w.data->actuator_force[muscles++];
    }
    s.mean_tension_n /= std::max(1, muscles);
    return s;
  }
  // MuJoCo reports overflowing contact or constraint buffers as warnings, not errors.
  int warnings() const {
    int count = 0;
    for (const auto& thread : threads_) {
      for (const Instance& w : thread) {
        for (int i = 0; i < mjNWARNING; ++i) count += w.data->warning[i].number;
      }
    }
    return count;
  }

 protected:
  std::size_t world_count() const override { return threads_.size(); }
  void reset(std::size_t world) override {
    for (Instance& w : threads_[world]) reset_mujoco(w.model, w.data.get(), w.robots);
  }
  void advance(std::size_t world, long steps) override {
    for (const Instance& w : threads_[world]) {
      for (long i = 0; i < steps; ++i) mj_step(w.model, w.data.get());
      for (int i = 0; i < w.model->nq; ++i) {
        if (!std::isfinite(w.data->qpos[i])) throw std::runtime_error("MuJoCo: state not finite");
      }
    }
  }

 private:
  struct Instance {
    const mjModel* model;
    std::unique_ptr<mjData, DataDeleter> data;
    std::vector<sim::RobotPlacement> robots;
  };
  std::map<int, std::unique_ptr<mjModel, ModelDeleter>> models_;
  std::vector<std::vector<Instance>> threads_;  // each thread's worlds
};

// A run counts when other processes used under 10 % of the machine meanwhile.
constexpr double kCleanOtherLoad = 0.1;

nlohmann::json to_json(const Snapshot& s) {
  return {{"com_height_m", s.com_height_m},
          {"contacts", s.contacts},
          {"mean_tension_n", s.mean_tension_n},
          {"speed_m_s", s.speed_m_s}};
}

int run(const Options& options) {
  check_out_folder(options.out);
  const int all_cores = options.threads > 0
                            ? options.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const sim::TensegrityModel model = sim::load_model_preset(options.model);
  if (options.face >= model.hull_faces.size()) {
    throw config::ConfigError("--face " + std::to_string(options.face) + ": model '" + model.name +
                              "' has faces 0-" + std::to_string(model.hull_faces.size() - 1));
  }

  if (!options.mjcf_out.empty()) {
    config::write_file_atomically(
        options.mjcf_out,
        mjcf_from(grid_placements(
            model, *std::max_element(options.robots.begin(), options.robots.end()), options.face)));
  }
  std::vector<int> thread_counts{1};
  if (all_cores > 1) thread_counts.push_back(all_cores);
  std::vector<Config> configs;
  for (int robots : options.robots) {
    for (int threads : thread_counts) configs.push_back(make_config(robots, threads));
  }

  // Other work on the machine skews the figures: record how busy it was.
  std::array<double, 3> load{};
  getloadavg(load.data(), 3);
  fmt::print(stderr, "[bench] load average before: {:.2f} {:.2f} {:.2f}\n", load[0], load[1],
             load[2]);
  // Every measurement simulates the same robot-seconds (the largest count for --seconds), so
  // that small configurations are not timed over a few tens of milliseconds.
  int most_robots = 1;
  for (const Config& config : configs) most_robots = std::max(most_robots, config.total_robots());
  const double robot_seconds = options.seconds * most_robots;
  auto seconds_of = [&](const Config& config) { return robot_seconds / config.total_robots(); };
  fmt::print(stderr,
             "[bench] model {} ({} rods, {} muscles), {:g} simulated robot-s per run, {} rounds, "
             "threads {}, MuJoCo {}\n",
             model.name, model.rods.size(), model.muscles.size(), robot_seconds, options.rounds,
             all_cores > 1 ? fmt::format("1 and {}", all_cores) : "1", mj_versionString());
  // runners[config][engine]; no mujoco_split where every world holds one robot anyway
  std::vector<std::array<std::unique_ptr<Runner>, kEngines>> runners;
  for (const Config& config : configs) {
    auto& row = runners.emplace_back();
    row[0] = std::make_unique<IcosaRunner>(model, config, options.face, false);
    row[1] = std::make_unique<MujocoRunner>(model, config, options.face, false);
    if (*std::max_element(config.per_world.begin(), config.per_world.end()) > 1) {
      row[2] = std::make_unique<MujocoRunner>(model, config, options.face, true);
    }
    if (config.threads > 1) {
      row[3] = std::make_unique<IcosaRunner>(model, config, options.face, true);
    }
  }
  // Unmeasured warm-up: page in every world's memory and code once.
  for (auto& row : runners) {
    for (auto& runner : row) {
      if (runner) runner->run(std::min(0.2, options.seconds));
    }
  }

  // samples[config][engine]: robot-s per wall-s of each round
  std::vector<std::array<std::vector<double>, kEngines>> samples(configs.size());
  std::vector<std::array<std::vector<double>, kEngines>> cpu_shares(configs.size());
  std::vector<std::array<std::vector<double>, kEngines>> other_loads(configs.size());
  std::vector<std::array<Snapshot, kEngines>> snapshots(configs.size());
  double highest_other_load = 0.0;
  const auto started = SteadyClock::now();
  for (int round = 0; round < options.rounds; ++round) {
    for (std::size_t c = 0; c < configs.size(); ++c) {
      // Rotate which engine goes first, so none always follows the same other.
      std::vector<std::size_t> order;
      for (std::size_t e = 0; e < kEngines; ++e) {
        if (runners[c][e]) order.push_back(e);
      }
      std::rotate(order.begin(), order.begin() + (round + c) % order.size(), order.end());
      for (std::size_t e : order) {
        Runner& runner = *runners[c][e];
        const Timing timing = runner.run(seconds_of(configs[c]));
        const double rate = robot_seconds / timing.wall_s;
        samples[c][e].push_back(rate);
        cpu_shares[c][e].push_back(timing.cpu_share);
        other_loads[c][e].push_back(timing.other_load);
        highest_other_load = std::max(highest_other_load, timing.other_load);
        snapshots[c][e] = runner.snapshot();
        fmt::print(stderr,
                   "[bench] round {}/{}: {:<12} {:>2} robots x {} threads: {:7.1f} robot-s/s "
                   "(cpu share {:.2f}, other load {:.2f})\n",
                   round + 1, options.rounds, to_string(static_cast<Engine>(e)),
                   configs[c].total_robots(), configs[c].threads, rate, timing.cpu_share,
                   timing.other_load);
      }
    }
  }
  const double measure_s = std::chrono::duration<double>(SteadyClock::now() - started).count();

  // This machine is shared: a run during which other work took a noticeable part of the
  // machine says nothing about either engine, so it is left out.
  auto is_clean = [](double other_load) { return other_load < kCleanOtherLoad; };
  fmt::print(
      "Simulated robot-s per wall-s: medians over clean rounds (of {}) of {:g} robot-s each, "
      "{:g} s Euler steps;\nratios: median of the same round's ratios\n",
      options.rounds, robot_seconds, kStepS);
  fmt::print("{:>6} {:>7} {:>6} {:>7} {:>7} {:>7} {:>7} {:>12} {:>11} {:>11} {:>12}\n", "robots",
             "threads", "worlds", "icosa", "pool", "mujoco", "split", "icosa/mujoco", "pool/mujoco",
             "icosa/split", "clean rounds");
  nlohmann::json results = nlohmann::json::array();
  nlohmann::json targets = nlohmann::json::array();
  constexpr std::size_t kIcosa = 0, kMujoco = 1, kSplit = 2, kPool = 3;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const Config& config = configs[c];
    std::array<RobustMedian, kEngines> rate{};
    std::array<std::vector<bool>, kEngines> clean;
    for (std::size_t e = 0; e < kEngines; ++e) {
      for (double load : other_loads[c][e]) clean[e].push_back(is_clean(load));
      rate[e] = robust_median(samples[c][e], clean[e]);
    }
    auto has = [&](std::size_t e) { return !samples[c][e].empty(); };
    // Engine a over engine b, round by round (adjacent runs, alike conditions).
    auto ratio = [&](std::size_t a, std::size_t b) {
      if (!has(a) || !has(b)) return RobustMedian{};
      std::vector<double> ratios;
      std::vector<bool> keep;
      for (std::size_t r = 0; r < samples[c][a].size(); ++r) {
        ratios.push_back(samples[c][a][r] / samples[c][b][r]);
        keep.push_back(clean[a][r] && clean[b][r]);
      }
      return robust_median(ratios, keep);
    };
    auto cell = [](bool present, double value, const char* format) {
      return present ? fmt::format(fmt::runtime(format), value) : std::string("-");
    };
    const RobustMedian icosa_over_mujoco = ratio(kIcosa, kMujoco);
    const RobustMedian pool_over_mujoco = ratio(kPool, kMujoco);
    const RobustMedian icosa_over_split = ratio(kIcosa, kSplit);
    std::string clean_rounds;
    for (std::size_t e : {kIcosa, kPool, kMujoco, kSplit}) {
      if (!has(e)) continue;
      clean_rounds += (clean_rounds.empty() ? "" : "/") + std::to_string(rate[e].clean);
    }
    fmt::print("{:>6} {:>7} {:>6} {:>7.1f} {:>7} {:>7.1f} {:>7} {:>12.2f} {:>11} {:>11} {:>12}\n",
               config.total_robots(), config.threads, config.per_world.size(), rate[kIcosa].value,
               cell(has(kPool), rate[kPool].value, "{:.1f}"), rate[kMujoco].value,
               cell(has(kSplit), rate[kSplit].value, "{:.1f}"), icosa_over_mujoco.value,
               cell(has(kPool), pool_over_mujoco.value, "{:.2f}"),
               cell(has(kSplit), icosa_over_split.value, "{:.2f}"), clean_rounds);
    nlohmann::json row = {{"robots", config.robots},
                          {"threads", config.threads},
                          {"total_robots", config.total_robots()},
                          {"robots_per_world", config.per_world},
                          {"simulated_s", seconds_of(config)},
                          {"ratio_icosa_over_mujoco", to_json(icosa_over_mujoco)}};
    for (std::size_t e = 0; e < kEngines; ++e) {
      if (!has(e)) continue;
      row[to_string(static_cast<Engine>(e))] = {{"robot_s_per_s", to_json(rate[e])},
                                                {"samples", samples[c][e]},
                                                {"cpu_share", cpu_shares[c][e]},
                                                {"other_load", other_loads[c][e]},
                                                {"robot0_at_end", to_json(snapshots[c][e])}};
    }
    if (has(kPool)) row["ratio_icosa_pool_over_mujoco"] = to_json(pool_over_mujoco);
    if (has(kSplit)) row["ratio_icosa_over_mujoco_split"] = to_json(icosa_over_split);
    results.push_back(row);
    targets.push_back({{"target", fmt::format("icosa >= mujoco, {} robots x {} threads",
                                              config.total_robots(), config.threads)},
                       {"value", icosa_over_mujoco.value},
                       {"met", icosa_over_mujoco.value >= 1.0}});
    if (has(kPool)) {
      targets.push_back({{"target", fmt::format("icosa_pool >= mujoco, {} robots x {} threads",
                                                config.total_robots(), config.threads)},
                         {"value", pool_over_mujoco.value},
                         {"met", pool_over_mujoco.value >= 1.0}});
    }
    if (config.robots == 24 && config.threads == all_cores && all_cores > 1) {
      for (std::size_t e : {kIcosa, kPool}) {
        targets.push_back({{"target", fmt::format("{}: 24 robots on {} threads >= 48 robot-s/s",
                                                  to_string(static_cast<Engine>(e)), all_cores)},
                           {"value", rate[e].value},
                           {"met", rate[e].value >= 48.0}});
      }
    }
  }
  fmt::print("Targets:\n");
  for (const auto& target : targets) {
    fmt::print("  {:<50} {:7.2f}  {}\n", target["target"].get<std::string>(),
               target["value"].get<double>(), target["met"].get<bool>() ? "met" : "MISSED");
  }
  fmt::print(
      "Robot 0 after {:g} s (centre of mass height m, contacts, mean tension N, speed m/s):\n",
      seconds_of(configs.front()));
  for (std::size_t e = 0; e < 2; ++e) {
    const Snapshot& s = snapshots.front()[e];
    fmt::print("  {:<6} {:.4f} {:>2} {:7.2f} {:.2e}\n", to_string(static_cast<Engine>(e)),
               s.com_height_m, s.contacts, s.mean_tension_n, s.speed_m_s);
  }
  int warnings = 0;
  for (auto& row : runners) {
    for (std::size_t e : {1, 2}) {  // the MuJoCo engines
      if (row[e]) warnings += static_cast<MujocoRunner&>(*row[e]).warnings();
    }
  }
  if (warnings > 0) fmt::print(stderr, "[bench] MuJoCo raised {} warnings\n", warnings);
  if (highest_other_load >= kCleanOtherLoad) {
    fmt::print(stderr,
               "[bench] warning: other work ran during some runs (up to {:.0f} % of the machine); "
               "those rounds are left out of the medians (clean rounds column); a row with 0 "
               "clean rounds is not trustworthy: rerun on a quiet machine\n",
               100 * highest_other_load);
  }
  fmt::print(stderr, "[bench] measured in {:.1f} s\n", measure_s);

  if (!options.out.empty()) {
    const nlohmann::json config = {{"model", model.name},
                                   {"face", options.face},
                                   {"start_height_m", kStartHeightM},
                                   {"grid_spacing_m", kGridSpacingM},
                                   {"step_s", kStepS},
                                   {"seconds", options.seconds},
                                   {"robot_seconds_per_run", robot_seconds},
                                   {"rounds", options.rounds},
                                   {"all_cores_threads", all_cores}};
    write_report(options.out, "sim_speed", config,
                 {{"mujoco_version", mj_versionString()},
                  {"load_average_before", load},
                  {"measure_s", measure_s},
                  {"mujoco_warnings", warnings},
                  {"highest_other_load", highest_other_load},
                  {"results", results},
                  {"targets", targets}});
  }
  return 0;
}

}  // namespace
}  // namespace icosa::bench

int main(int argc, char** argv) {
  using namespace icosa::bench;
  Options options;
  CLI::App app{
      "Simulated robot-seconds per wall-second of the icosa Simbody world against MuJoCo on the "
      "same model (1 ms Euler steps, robots resting on the ground 5 m apart), on one thread and "
      "on all cores (independent worlds, one per thread)."};
  app.add_option("--seconds", options.seconds,
                 "Simulated seconds per measurement of the most robots; fewer robots simulate "
                 "proportionally longer (the same robot-seconds)")
      ->check(CLI::Range(0.01, 1e4))
      ->capture_default_str();
  app.add_option("--rounds", options.rounds, "Rounds; the engines alternate within each")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  app.add_option("--robots", options.robots, "Robot counts to measure")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--threads", options.threads, "Threads for 'all cores' (0: hardware threads)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  app.add_option("--model", options.model, "Robot model preset")->capture_default_str();
  app.add_option("--face", options.face, "Hull face every robot starts on")->capture_default_str();
  app.add_option("--out", options.out, "Also write the results to this JSON file");
  app.add_option("--mjcf", options.mjcf_out,
                 "Also write the MuJoCo model (MJCF) of the largest --robots count here");
  CLI11_PARSE(app, argc, argv);

  return run_guarded([&] { return run(options); });
}
