// Simulation speed in robot-seconds per wall-second: our Simbody world (sim::world::World) against
// MuJoCo 2.2 simulating the same robots, built from the same TensegrityModel, at the same 1 ms
// fixed step, on one thread and on all cores. Engines alternate within every round so that
// machine noise hits both alike. MuJoCo is a benchmark peer only; nothing outside bench/ links
// it. Results and method: docs/benchmarks.md.
//
// What the MuJoCo peer simulates (mjcf_from): each rod a free body whose one geom is a capsule
// from rod end to rod end of the rod's radius (its hemispherical caps are the end caps that
// touch the ground; there are no separate end spheres, so no double contact). Every geom,
// floor included, has contype = conaffinity = 1: a capsule collides with the floor plane along
// its whole shaft, with the other rods of its robot and with the rods of other robots in the
// same mjData (MuJoCo filters only geoms of one body and parent-child pairs, and the world
// body, every rod's parent, is exempt from the latter). Friction: one coefficient, our static
// one (1.0), pyramidal cone, condim 3. Mass and inertia are explicit (`inertial`): a tube of
// tube_mass_fraction of the rod's mass plus a solid sphere of the rod's radius at each end
// holding half the rest, as sim::world::World models a rod (rod_inertia).
//
// Which variants share a world, and so have robot-robot contact: icosa_world (one sim::world::World
// of every robot, WorldSpec::threads = T) and mujoco_world (one mjData of every robot; MuJoCo 2.2
// steps an mjData on one thread) do, for all robots: they are the like-for-like comparison.
// icosa_per_thread and mujoco_per_thread (one world per thread) have contact only among the
// robots of each thread's world; mujoco_per_robot (a 1-robot mjData per robot) has none.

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
#include "sim/model/rod_inertia.hpp"
#include "sim/model/tensegrity_model.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/world.hpp"

namespace icosa::bench {
namespace {

using SteadyClock = std::chrono::steady_clock;
using Quaternion = std::array<double, 4>;
using sim::geometry::Vec3;

constexpr double kStepS = 0.001;
// Centre height, as `icosa sim`: the base face's end caps start 14 mm into the floor, so the
// robot pops up and settles on that face within about a second (both engines alike).
constexpr double kStartHeightM = 0.7;
// Centre-to-centre distance of neighbouring robots on the grid (--spacing): 5 m, no two touch.
constexpr double kDefaultSpacingM = 5.0;
constexpr double kGravity = 9.81;

struct Options {
  double seconds = 3.0;
  int rounds = 5;
  int threads = 0;  // 0: std::thread::hardware_concurrency()
  std::vector<int> robots{1, 24};
  std::string model = "superball";
  std::size_t face = 0;
  double spacing_m = kDefaultSpacingM;
  std::string out;
  std::string mjcf_out;
};

// icosa_world: one sim::world::World holding every robot with WorldSpec::threads = T (its own
// shards and step pool, what a world file's `threads: T` gives). mujoco_world: one mjData holding
// every robot, on one thread. icosa_per_thread / mujoco_per_thread: independent worlds, one per
// thread (Config::per_world). mujoco_per_robot: a 1-robot mjData per robot (see MujocoRunner).
enum class Engine {
  icosa_world,
  mujoco_world,
  icosa_per_thread,
  mujoco_per_thread,
  mujoco_per_robot
};
constexpr std::size_t kEngines = 5;
constexpr std::size_t kIcosaWorld = 0, kMujocoWorld = 1, kIcosaPerThread = 2, kMujocoPerThread = 3,
                      kMujocoPerRobot = 4;
const char* to_string(Engine engine) {
  switch (engine) {
    case Engine::icosa_world:
      return "icosa_world";
    case Engine::mujoco_world:
      return "mujoco_world";
    case Engine::icosa_per_thread:
      return "icosa_per_thread";
    case Engine::mujoco_per_thread:
      return "mujoco_per_thread";
    case Engine::mujoco_per_robot:
      return "mujoco_per_robot";
  }
  return "?";
}
const char* engine_name(std::size_t e) { return to_string(static_cast<Engine>(e)); }

// Which robots an engine's robots can touch (see the file comment).
const char* robot_contact(std::size_t e) {
  switch (e) {
    case kIcosaWorld:
    case kMujocoWorld:
      return "all robots";
    case kIcosaPerThread:
    case kMujocoPerThread:
      return "the robots of its thread's world";
    default:
      return "none";
  }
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

// N robots resting face down on a square grid, `spacing_m` apart. At the default 5 m no two can
// touch; at 1.2 m (superball, face 0) they start apart and some touch once settled; at 1.1 m and
// below neighbours start interpenetrating, and at 1 m many stay in contact.
std::vector<sim::world::RobotPlacement> grid_placements(const sim::model::TensegrityModel& model,
                                                        int robots, std::size_t face,
                                                        double spacing_m) {
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(robots))));
  const Quaternion orientation = sim::world::face_down_orientation(model, face);
  std::vector<sim::world::RobotPlacement> placements;
  for (int i = 0; i < robots; ++i) {
    placements.push_back(sim::world::RobotPlacement{
        model, Vec3{spacing_m * (i % columns), spacing_m * (i / columns), kStartHeightM},
        orientation});
  }
  return placements;
}

// ---- our engine ----

std::unique_ptr<sim::world::World> make_icosa_world(
    const std::vector<sim::world::RobotPlacement>& robots, unsigned threads) {
  sim::world::WorldSpec spec;
  spec.robots = robots;
  spec.step_s = kStepS;
  spec.gravity_m_s2 = kGravity;
  spec.threads = threads;
  return std::make_unique<sim::world::World>(std::move(spec));
}

// ---- MuJoCo: the same robots as MJCF ----

std::string num(double value) { return fmt::format("{:.17g}", value); }

constexpr std::size_t kContactsPerRobot = 24;  // MuJoCo's nconmax per robot

// Each rod is a body at its centre with world-aligned axes (so qpos0 is the placement), a free
// joint, the tube-and-caps inertia of rod_inertia, a capsule of the rod's radius from end to
// end (its hemispherical caps are exactly our rod-end contact spheres) and a site at each end.
// Each enabled muscle is a spatial tendon between its two sites with a cable-only actuator:
// force = k ctrl - k l - c dl/dt, limited to [-1e6, 0] (never pushes); ctrl = rest length.
// Every geom has contype = conaffinity = 1, so MuJoCo collides each capsule with the floor,
// with the robot's other rods and with every other robot's rods (geom body = rod: MuJoCo skips
// only geoms of the same body and of parent and child bodies, never the world's).
std::string mjcf_from(const std::vector<sim::world::RobotPlacement>& robots) {
  std::string bodies, tendons, actuators;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const sim::model::TensegrityModel& model = robots[r].model;
    std::vector<Vec3> world_nodes;
    for (const Vec3& node : model.nodes) {
      const Vec3 turned = rotate(robots[r].orientation, node);
      world_nodes.push_back({turned.x + robots[r].position_m.x, turned.y + robots[r].position_m.y,
                             turned.z + robots[r].position_m.z});
    }
    for (std::size_t k = 0; k < model.rods.size(); ++k) {
      const sim::model::RodSpec& rod = model.rods[k];
      const Vec3& a = world_nodes[static_cast<std::size_t>(rod.node_a)];
      const Vec3& b = world_nodes[static_cast<std::size_t>(rod.node_b)];
      const Vec3 centre{(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2};
      const Vec3 ea{a.x - centre.x, a.y - centre.y, a.z - centre.z};
      const Vec3 eb{b.x - centre.x, b.y - centre.y, b.z - centre.z};
      const double length = 2 * std::sqrt(ea.x * ea.x + ea.y * ea.y + ea.z * ea.z);
      const std::array<double, 3> d{(b.x - a.x) / length, (b.y - a.y) / length,
                                    (b.z - a.z) / length};  // the rod's axis
      const sim::model::RodInertia rod_i =
          sim::model::rod_inertia(rod, length);  // as sim::world::World models it
      // I = It (1 - d d^T) + Ia d d^T in the world-aligned body frame
      auto inertia = [&](int i, int j) {
        return (i == j ? rod_i.transverse_kg_m2 : 0.0) +
               (rod_i.axial_kg_m2 - rod_i.transverse_kg_m2) * d[i] * d[j];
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
          num(inertia(1, 2)), num(rod.radius_m), num(ea.x), num(ea.y), num(ea.z), num(eb.x),
          num(eb.y), num(eb.z), rod.node_a, rod.node_b);
    }
    for (std::size_t i = 0; i < model.muscles.size(); ++i) {
      const sim::model::MuscleSpec& muscle = model.muscles[i];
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
  const sim::model::ContactSpec& contact = robots.front().model.contact;
  // Buffers: per robot 24 contacts (a settled robot has 3-4 with the floor; a capsule makes at
  // most 2 with the plane and with another capsule; robots in a crowd add a few), 4 rows each
  // (pyramidal cone, condim 3). MuJoCo 2.2 preallocates for njmax (some of it njmax x njmax):
  // 18432 rows failed to load. An overflow is a MuJoCo warning, which the program reports.
  // Contact: MuJoCo's own soft-constraint model at its default solref/solimp (it has no
  // Hunt-Crossley spring to copy our 1e5 N/m into), pyramidal friction cone, one coefficient
  // for sticking and sliding: mu = our static friction (1.0; our dynamic one is 0.8), the same
  // for every pair (MuJoCo takes the larger of two geoms' coefficients).
  return fmt::format(
      "<mujoco model=\"icosa_bench\">\n"
      "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      "  <option timestep=\"{0}\" integrator=\"Euler\" gravity=\"0 0 {1}\"/>\n"
      "  <size njmax=\"{2}\" nconmax=\"{3}\"/>\n"
      "  <default><geom contype=\"1\" conaffinity=\"1\" condim=\"3\" friction=\"{4} 0.005 "
      "0.0001\"/></default>\n"
      "  <worldbody>\n"
      "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\"/>\n"
      "{5}"
      "  </worldbody>\n"
      "  <tendon>\n{6}  </tendon>\n"
      "  <actuator>\n{7}  </actuator>\n"
      "</mujoco>\n",
      num(kStepS), num(-kGravity), 4 * kContactsPerRobot * robots.size(),
      kContactsPerRobot * robots.size(), num(contact.static_friction), bodies, tendons, actuators);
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
                  const std::vector<sim::world::RobotPlacement>& robots) {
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
  int contacts = 0;  // with the ground (icosa: rod ends in contact; MuJoCo: contacts)
  // Contacts of robot 0's rods with its own other rods and with other robots' rods (pairs).
  int own_rod_contacts = -1;
  int other_robot_contacts = -1;
  double mean_tension_n = 0.0;
  double speed_m_s = 0.0;
};

// MuJoCo's contacts by kind. Geoms: 0 the floor, then one capsule per rod, robot by robot.
struct ContactCount {
  int ground = 0;
  int own_rods = 0;      // two rods of one robot
  int other_robots = 0;  // rods of two robots
};

// The contacts in `data` that involve robot `robot` (all robots when negative).
ContactCount count_contacts(const mjModel* model, const mjData* data, int rods_per_robot,
                            int robot) {
  auto robot_of = [&](int geom) {
    const int body = model->geom_bodyid[geom];
    return body == 0 ? -1 : (body - 1) / rods_per_robot;
  };
  ContactCount count;
  for (int c = 0; c < data->ncon; ++c) {
    const int a = robot_of(data->contact[c].geom1);
    const int b = robot_of(data->contact[c].geom2);
    if (robot >= 0 && a != robot && b != robot) continue;
    if (a < 0 || b < 0) {
      ++count.ground;
    } else if (a == b) {
      ++count.own_rods;
    } else {
      ++count.other_robots;
    }
  }
  return count;
}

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
  // or when our threads sat idle (icosa_world on several threads waits at a barrier every step).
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
  // A sim::world::World per entry of `per_world` (its robot count), each stepping on
  // `world_threads` threads of its own, the worlds on threads of their own.
  IcosaRunner(const sim::model::TensegrityModel& model, const std::vector<int>& per_world,
              unsigned world_threads, std::size_t face, double spacing_m)
      : threads_(per_world.size() * world_threads) {
    for (int n : per_world) {
      worlds_.push_back(
          make_icosa_world(grid_placements(model, n, face, spacing_m), world_threads));
    }
  }
  Snapshot snapshot() override {
    const sim::world::RobotReading reading = worlds_.front()->read(0);
    Snapshot s;
    s.com_height_m = reading.centre_of_mass_m.z;
    s.contacts = static_cast<int>(
        std::count(reading.node_in_contact.begin(), reading.node_in_contact.end(), true));
    s.own_rod_contacts = reading.rod_contacts;
    s.other_robot_contacts = reading.robot_contacts;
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
  std::vector<std::unique_ptr<sim::world::World>> worlds_;
};

class MujocoRunner final : public Runner {
 public:
  // A thread per entry of `per_thread` (its robot count), stepping one mjData of those robots.
  // Worlds of equal size share one mjModel (read-only while stepping); each has its own mjData.
  // With `one_robot_per_model` a thread's robots are instead as many 1-robot mjData, stepped one
  // after another: MuJoCo 2.2's costs grow faster than linearly with the model (its actuator
  // moment matrix is dense, actuators x dofs), so that is its best arrangement for many robots,
  // but robots in different mjData never touch.
  MujocoRunner(const sim::model::TensegrityModel& model, const std::vector<int>& per_thread,
               std::size_t face, double spacing_m, bool one_robot_per_model)
      : rods_per_robot_(static_cast<int>(model.rods.size())) {
    for (int n : per_thread) {
      std::vector<Instance>& thread = threads_.emplace_back();
      for (int i = 0; i < (one_robot_per_model ? n : 1); ++i) {
        auto placements = grid_placements(model, one_robot_per_model ? 1 : n, face, spacing_m);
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
    const sim::model::TensegrityModel& model = w.robots.front().model;
    Snapshot s;
    double mass = 0.0;
    std::array<double, 3> momentum{};
    for (int b = 1; b <= rods_per_robot_; ++b) {  // body 0 is the world; robot 0's rods follow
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
    const ContactCount contacts = count_contacts(w.model, w.data.get(), rods_per_robot_, 0);
    s.contacts = contacts.ground;
    s.own_rod_contacts = contacts.own_rods;
    s.other_robot_contacts = contacts.other_robots;
    int muscles = 0;
    for (std::size_t i = 0; i < model.muscles.size(); ++i) {
      if (!model.muscles[i].enabled) continue;
      s.mean_tension_n -= w.data->actuator_force[muscles++];
    }
    s.mean_tension_n /= std::max(1, muscles);
    return s;
  }
  // All contacts in the first thread's first mjData: at the start (after a reset, from
  // mj_forward) or as the last run left them.
  ContactCount contacts(bool at_start) {
    Instance& w = threads_.front().front();
    if (at_start) {
      reset_mujoco(w.model, w.data.get(), w.robots);
      mj_forward(w.model, w.data.get());
    }
    return count_contacts(w.model, w.data.get(), rods_per_robot_, -1);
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
    std::vector<sim::world::RobotPlacement> robots;
  };
  int rods_per_robot_;
  std::map<int, std::unique_ptr<mjModel, ModelDeleter>> models_;
  std::vector<std::vector<Instance>> threads_;  // each thread's worlds
};

// A run counts when other processes used under 10 % of the machine meanwhile.
constexpr double kCleanOtherLoad = 0.1;

nlohmann::json to_json(const Snapshot& s) {
  nlohmann::json json = {{"com_height_m", s.com_height_m},
                         {"ground_contacts", s.contacts},
                         {"mean_tension_n", s.mean_tension_n},
                         {"speed_m_s", s.speed_m_s}};
  if (s.own_rod_contacts >= 0) json["own_rod_contacts"] = s.own_rod_contacts;
  if (s.other_robot_contacts >= 0) json["other_robot_contacts"] = s.other_robot_contacts;
  return json;
}

std::string contacts_text(const ContactCount& c) {
  return fmt::format("{} with the ground, {} between rods of one robot, {} between robots",
                     c.ground, c.own_rods, c.other_robots);
}

int run(const Options& options) {
  check_out_folder(options.out);
  const int all_cores = options.threads > 0
                            ? options.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const sim::model::TensegrityModel model = sim::model::load_model_preset(options.model);
  if (options.face >= model.hull_faces.size()) {
    throw sim::config::ConfigError("--face " + std::to_string(options.face) + ": model '" +
                                   model.name + "' has faces 0-" +
                                   std::to_string(model.hull_faces.size() - 1));
  }

  if (!options.mjcf_out.empty()) {
    sim::config::write_file_atomically(
        options.mjcf_out,
        mjcf_from(grid_placements(model,
                                  *std::max_element(options.robots.begin(), options.robots.end()),
                                  options.face, options.spacing_m)));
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
             "[bench] model {} ({} rods, {} muscles), robots {:g} m apart, {:g} simulated robot-s "
             "per run, {} rounds, threads {}, MuJoCo {}\n",
             model.name, model.rods.size(), model.muscles.size(), options.spacing_m, robot_seconds,
             options.rounds, all_cores > 1 ? fmt::format("1 and {}", all_cores) : "1",
             mj_versionString());
  // runners[config][engine]. The world engines where every thread has a robot (one world of
  // every robot); the per-thread ones where there are several threads (on one they would be
  // the world engines again); MuJoCo per robot where a world would hold more than one.
  std::vector<std::array<std::unique_ptr<Runner>, kEngines>> runners;
  for (const Config& config : configs) {
    auto& row = runners.emplace_back();
    const auto threads = static_cast<unsigned>(config.threads);
    if (config.robots >= config.threads) {
      row[kIcosaWorld] = std::make_unique<IcosaRunner>(model, std::vector<int>{config.robots},
                                                       threads, options.face, options.spacing_m);
      row[kMujocoWorld] = std::make_unique<MujocoRunner>(model, std::vector<int>{config.robots},
                                                         options.face, options.spacing_m, false);
    }
    if (config.threads > 1) {
      row[kIcosaPerThread] = std::make_unique<IcosaRunner>(model, config.per_world, 1u,
                                                           options.face, options.spacing_m);
      row[kMujocoPerThread] = std::make_unique<MujocoRunner>(model, config.per_world, options.face,
                                                             options.spacing_m, false);
    }
    if (*std::max_element(config.per_world.begin(), config.per_world.end()) > 1) {
      row[kMujocoPerRobot] = std::make_unique<MujocoRunner>(model, config.per_world, options.face,
                                                            options.spacing_m, true);
    }
  }
  auto mujoco = [](const std::unique_ptr<Runner>& runner) {
    return dynamic_cast<MujocoRunner*>(runner.get());
  };
  // The contacts MuJoCo finds in its largest world before the first step: robots that touch
  // (or interpenetrate) from the start when --spacing is small.
  MujocoRunner* largest = nullptr;
  int largest_robots = 0;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    if (runners[c][kMujocoWorld] && configs[c].robots > largest_robots) {
      largest = mujoco(runners[c][kMujocoWorld]);
      largest_robots = configs[c].robots;
    }
  }
  ContactCount start_contacts;
  if (largest != nullptr) {
    start_contacts = largest->contacts(true);
    fmt::print(stderr, "[bench] MuJoCo, {} robots, at the start: {}\n", largest_robots,
               contacts_text(start_contacts));
    if (start_contacts.other_robots > 0) {
      fmt::print(stderr,
                 "[bench] note: at --spacing {:g} robots start interpenetrating; both engines "
                 "push them apart in the first steps\n",
                 options.spacing_m);
    }
  }
  // Unmeasured warm-up: page in every world's memory and code once.
  for (auto& row : runners) {
    for (auto& runner : row) {
      if (runner) runner->run(std::min(0.2, options.seconds));
    }
  }
  ContactCount warm_contacts;
  if (largest != nullptr) {
    warm_contacts = largest->contacts(false);
    fmt::print(stderr, "[bench] MuJoCo, {} robots, after {:g} s: {}\n", largest_robots,
               std::min(0.2, options.seconds), contacts_text(warm_contacts));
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
                   "[bench] round {}/{}: {:<17} {:>2} robots x {} threads: {:7.1f} robot-s/s "
                   "(cpu share {:.2f}, other load {:.2f})\n",
                   round + 1, options.rounds, engine_name(e), configs[c].total_robots(),
                   configs[c].threads, rate, timing.cpu_share, timing.other_load);
      }
    }
  }
  const double measure_s = std::chrono::duration<double>(SteadyClock::now() - started).count();

  // This machine is shared: a run during which other work took a noticeable part of the
  // machine says nothing about either engine, so it is left out.
  auto is_clean = [](double other_load) { return other_load < kCleanOtherLoad; };
  fmt::print(
      "Simulated robot-s per wall-s: medians over clean rounds (of {}) of {:g} robot-s each, "
      "{:g} s Euler steps, robots {:g} m apart;\nratios: median of the same round's ratios. "
      "Robot-robot contact: world columns all robots (one world: the like-for-like comparison),\n"
      "per-thread columns only within each thread's world, MuJoCo per robot none.\n",
      options.rounds, robot_seconds, kStepS, options.spacing_m);
  fmt::print("{:>6} {:>7} | {:>7} {:>7} {:>6} | {:>6} {:>7} {:>7} {:>6} | {:>7} {:>6} | {:>12}\n",
             "", "", "world", "world", "", "per-", "thread", "thread", "", "mujoco", "world/", "");
  fmt::print("{:>6} {:>7} | {:>7} {:>7} {:>6} | {:>6} {:>7} {:>7} {:>6} | {:>7} {:>6} | {:>12}\n",
             "robots", "threads", "icosa", "mujoco", "ratio", "worlds", "icosa", "mujoco", "ratio",
             "/robot", "/robot", "clean rounds");
  nlohmann::json results = nlohmann::json::array();
  nlohmann::json targets = nlohmann::json::array();
  auto add_target = [&](std::string name, double value, double at_least) {
    targets.push_back({{"target", std::move(name)},
                       {"value", value},
                       {"at_least", at_least},
                       {"met", value >= at_least}});
  };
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
    const RobustMedian world_ratio = ratio(kIcosaWorld, kMujocoWorld);
    const RobustMedian per_thread_ratio = ratio(kIcosaPerThread, kMujocoPerThread);
    const RobustMedian world_over_per_robot = ratio(kIcosaWorld, kMujocoPerRobot);
    std::string clean_rounds;
    for (std::size_t e = 0; e < kEngines; ++e) {
      if (!has(e)) continue;
      clean_rounds += (clean_rounds.empty() ? "" : "/") + std::to_string(rate[e].clean);
    }
    fmt::print("{:>6} {:>7} | {:>7} {:>7} {:>6} | {:>6} {:>7} {:>7} {:>6} | {:>7} {:>6} | {:>12}\n",
               config.total_robots(), config.threads,
               cell(has(kIcosaWorld), rate[kIcosaWorld].value, "{:.1f}"),
               cell(has(kMujocoWorld), rate[kMujocoWorld].value, "{:.1f}"),
               cell(has(kIcosaWorld), world_ratio.value, "{:.2f}"),
               has(kIcosaPerThread) ? std::to_string(config.per_world.size()) : std::string("-"),
               cell(has(kIcosaPerThread), rate[kIcosaPerThread].value, "{:.1f}"),
               cell(has(kMujocoPerThread), rate[kMujocoPerThread].value, "{:.1f}"),
               cell(has(kIcosaPerThread), per_thread_ratio.value, "{:.2f}"),
               cell(has(kMujocoPerRobot), rate[kMujocoPerRobot].value, "{:.1f}"),
               cell(has(kMujocoPerRobot) && has(kIcosaWorld), world_over_per_robot.value, "{:.2f}"),
               clean_rounds);
    nlohmann::json row = {{"robots", config.robots},
                          {"threads", config.threads},
                          {"total_robots", config.total_robots()},
                          {"robots_per_thread_world", config.per_world},
                          {"simulated_s", seconds_of(config)}};
    for (std::size_t e = 0; e < kEngines; ++e) {
      if (!has(e)) continue;
      row[engine_name(e)] = {
          {"robot_s_per_s", to_json(rate[e])}, {"robot_robot_contact", robot_contact(e)},
          {"samples", samples[c][e]},          {"cpu_share", cpu_shares[c][e]},
          {"other_load", other_loads[c][e]},   {"robot0_at_end", to_json(snapshots[c][e])}};
    }
    if (has(kIcosaWorld)) row["ratio_icosa_world_over_mujoco_world"] = to_json(world_ratio);
    if (has(kIcosaPerThread)) {
      row["ratio_icosa_per_thread_over_mujoco_per_thread"] = to_json(per_thread_ratio);
    }
    if (has(kIcosaWorld) && has(kMujocoPerRobot)) {
      row["ratio_icosa_world_over_mujoco_per_robot"] = to_json(world_over_per_robot);
    }
    results.push_back(row);
    // The targets of issue 9, on the like-for-like (one-world) comparison.
    if (has(kIcosaWorld) && config.robots == 1 && config.threads == 1) {
      add_target("icosa_world >= 1.4 x mujoco_world, 1 robot x 1 thread", world_ratio.value, 1.4);
    }
    if (has(kIcosaWorld) && config.robots == 24) {
      add_target(
          fmt::format("icosa_world >= 2 x mujoco_world, 24 robots x {} threads", config.threads),
          world_ratio.value, 2.0);
      if (config.threads == all_cores && all_cores > 1) {
        add_target(fmt::format("icosa_world: 24 robots on {} threads >= 120 robot-s/s", all_cores),
                   rate[kIcosaWorld].value, 120.0);
      }
    }
  }
  fmt::print("Targets (issue 9, one world of every robot in both engines):\n");
  if (targets.empty()) fmt::print("  none among these --robots (the targets are at 1 and 24)\n");
  for (const auto& target : targets) {
    fmt::print("  {:<56} {:7.2f}  {}\n", target["target"].get<std::string>(),
               target["value"].get<double>(), target["met"].get<bool>() ? "met" : "MISSED");
  }
  const std::size_t first = 0;
  fmt::print(
      "Robot 0 after {:g} s, {} robots x {} threads (centre of mass height m, contacts with the "
      "ground / own rods / other robots, mean tension N, speed m/s):\n",
      seconds_of(configs[first]), configs[first].total_robots(), configs[first].threads);
  for (std::size_t e = 0; e < kEngines; ++e) {
    if (samples[first][e].empty()) continue;
    const Snapshot& s = snapshots[first][e];
    auto count = [](int n) { return n < 0 ? std::string("-") : std::to_string(n); };
    fmt::print("  {:<17} {:.4f} {:>2} / {:>2} / {:>2} {:7.2f} {:.2e}\n", engine_name(e),
               s.com_height_m, s.contacts, count(s.own_rod_contacts), count(s.other_robot_contacts),
               s.mean_tension_n, s.speed_m_s);
  }
  int warnings = 0;
  for (auto& row : runners) {
    for (auto& runner : row) {
      if (MujocoRunner* m = mujoco(runner)) warnings += m->warnings();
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
    auto to_json = [](const ContactCount& c) {
      return nlohmann::json{
          {"ground", c.ground}, {"own_rods", c.own_rods}, {"other_robots", c.other_robots}};
    };
    const nlohmann::json config = {{"model", model.name},
                                   {"face", options.face},
                                   {"start_height_m", kStartHeightM},
                                   {"spacing_m", options.spacing_m},
                                   {"step_s", kStepS},
                                   {"seconds", options.seconds},
                                   {"robot_seconds_per_run", robot_seconds},
                                   {"rounds", options.rounds},
                                   {"all_cores_threads", all_cores},
                                   {"tube_mass_fraction", model.rods.front().tube_mass_fraction}};
    nlohmann::json fields = {{"mujoco_version", mj_versionString()},
                             {"load_average_before", load},
                             {"measure_s", measure_s},
                             {"mujoco_warnings", warnings},
                             {"highest_other_load", highest_other_load},
                             {"results", results},
                             {"targets", targets}};
    if (largest != nullptr) {
      fields["mujoco_world_contacts"] = {{"robots", largest_robots},
                                         {"at_start", to_json(start_contacts)},
                                         {"after_warm_up", to_json(warm_contacts)}};
    }
    write_report(options.out, "sim_speed", config, fields);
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
      "same model (1 ms Euler steps, robots resting on a grid on the ground, capsule rods that "
      "collide with the ground, each other and other robots), on one thread and on all cores: "
      "one world of every robot in each engine (the like-for-like comparison), independent "
      "worlds one per thread, and MuJoCo with a 1-robot model per robot."};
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
  app.add_option("--spacing", options.spacing_m,
                 "Distance between neighbouring robots on the grid, m, centre to centre (the "
                 "default keeps them apart; superball: at 1.2 some touch once settled, at 1 they "
                 "start interpenetrating and many stay in contact)")
      ->check(CLI::Range(0.01, 1e3))
      ->capture_default_str();
  app.add_option("--out", options.out, "Also write the results to this JSON file");
  app.add_option("--mjcf", options.mjcf_out,
                 "Also write the MuJoCo model (MJCF) of the largest --robots count here");
  CLI11_PARSE(app, argc, argv);

  return run_guarded([&] { return run(options); });
}
