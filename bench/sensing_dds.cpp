// 24 robots' end-cap sensor samples over real Fast DDS into a real state_estimator, on one
// core (issue 24): what bench_sensing_cost leaves out, the DDS traffic of end_cap_sensors.
//  - Publisher side: one robot's 60 s of end-cap samples, recorded once from a headless world
//    rolling by flop and roll (sim/sensors RobotSensors, as bench_sensing_cost), replayed for
//    every robot id, so that physics stays out of the measurement. Every 10 ms of sim time it
//    publishes each robot's due samples on end_cap_sensors and then the instant on clock, in
//    the world component's order and through the world's conversion (sensor_messages.hpp).
//  - Consumer: a state_estimator component in a container built from mission text, as
//    `icosa run` hosts it (robot_ids, model, start_m), publishing robot_state to a counter.
//  - One process pinned to CPU 0 (sched_setaffinity before Fast DDS starts a thread), as fast
//    as possible. Four passes a round, their order rotating: publish only (no reader: the
//    baseline), the estimator, the estimator beside a reader counting the samples (what
//    arrives of them; the estimator itself does not say), and the same estimators fed the
//    samples directly, without DDS (what DDS and the runtime add).
//   build/bench/bench_sensing_dds --seconds 10 --out runs/sensing_dds.json
#include <fmt/format.h>
#include <sched.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "bench/bench_support.hpp"
#include "components/builtin_components.hpp"
#include "components/runtime/container.hpp"
#include "components/runtime/message_time.hpp"
#include "components/runtime/participant.hpp"
#include "components/sensing/estimate_message.hpp"
#include "components/sensing/estimation/state_estimator.hpp"
#include "components/sensing/headless/estimator_setup.hpp"
#include "components/sensing/sensor_messages.hpp"
#include "components/sensing/state_estimator_component.hpp"
#include "components/world/sim_pacer.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_playback.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_policy.hpp"
#include "coordination/locomotion/learning_run.hpp"
#include "sim/config/yaml_field.hpp"
#include "sim/sensors/noise_stream.hpp"
#include "sim/sensors/robot_sensors.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_file.hpp"

namespace {

using namespace icosa;
namespace runtime = components::runtime;
namespace flop_roll = coordination::locomotion::flop_roll;
using SteadyClock = std::chrono::steady_clock;

constexpr double kRecordedS = 60.0;
constexpr double kSpacingM = 6.0;  // the estimators' start positions, a row as sensing_cost's
// Below the tests' domains (100 and up, cmake/IcosaTesting.cmake), not the missions' 0.
constexpr int kDefaultDomain = 96;
constexpr auto kWaitLimit = std::chrono::seconds(30);

double seconds_between(SteadyClock::time_point a, SteadyClock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Every thread started later (Fast DDS's, the executors') inherits the mask: one core in all.
void pin_to_cpu0() {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(0, &set);
  if (sched_setaffinity(0, sizeof(set), &set) != 0) {
    throw std::runtime_error(std::string("sched_setaffinity(CPU 0): ") + std::strerror(errno));
  }
}

// User and system time of every thread of the process (RUSAGE_SELF) or of the calling one.
double cpu_seconds(int who = RUSAGE_SELF) {
  rusage usage{};
  getrusage(who, &usage);
  const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

// One robot's end-cap samples at every sensor instant, as the world's sensors take them.
struct Recording {
  std::vector<double> times_s;                                   // instant k's sim time
  std::vector<std::vector<sim::sensors::EndCapSample>> samples;  // due at instant k
  std::vector<sim::geometry::Vec3> centre_m;  // the robot's true centre of mass then
  double start_x_m = 0.0, start_y_m = 0.0;
};

Recording record(const flop_roll::FlopRollPolicy& policy) {
  const sim::model::TensegrityModel model = sim::world::load_model_by_name(policy.model);
  sim::world::WorldSpec spec;
  spec.robots.push_back(coordination::locomotion::learning_placement(model));
  sim::world::World world(spec);
  world.reset();
  // The default settings: what a state_estimator given model and start_m assumes.
  const sim::sensors::SensorSpec sensing;
  sim::sensors::RobotSensors sensors(model, sensing,
                                     sim::sensors::robot_sensor_seed(sensing.seed, 0));
  const auto pool = std::make_shared<flop_roll::PooledFlopPolicy>(model, policy.lengths);
  const std::vector<flop_roll::FlopRollRobot> players{
      {pool, {{{{100.0, 0.0, 0.0}, std::nullopt}}, 0.0}, 0xFFFFFFu, nullptr}};
  Recording rec;
  rec.start_x_m = spec.robots[0].position_m.x;
  rec.start_y_m = spec.robots[0].position_m.y;
  const long every = std::max(1L, std::lround(1.0 / (sensing.rate_hz * world.spec().step_s)));
  const auto hook = [&](long steps) {
    // The world component's WorldSensors::due: after steps 10, 20, ... (the hook also runs
    // before the first step, which the world does not measure at).
    if (steps == 0 || steps % every != 0) return;
    sensors.measure(world, 0);
    rec.times_s.push_back(world.time_s());
    rec.samples.push_back(sensors.take_end_caps(world.time_s()));
    rec.centre_m.push_back(world.read(0).centre_of_mass_m);
  };
  flop_roll::play_flop_roll(world, players, sim::world::steps_of(world, kRecordedS),
                            policy.control_period_s, hook);
  return rec;
}

// The publisher side: a component with the world's two writers, written from the measuring
// thread (as bench_runtime_latency does; it stops writing before the component goes).
class SensorReplay final : public runtime::Component {
 public:
  using Component::Component;

  // Instant k for every robot id, then the clock: the world's order (step_and_publish), so an
  // estimator estimating at the clock has the instant's samples. Returns the samples written.
  long publish_instant(const Recording& rec, std::size_t k, int robots) const {
    long written = 0;
    for (int r = 0; r < robots; ++r) {
      for (const auto& s : rec.samples[k]) {
        if (end_caps_.publish(components::sensing::end_cap_message(r, s))) ++written;
      }
    }
    publish_clock(rec.times_s[k]);
    return written;
  }
  void publish_clock(double time_s) const {
    clock_.publish(components::world::clock_sample(time_s, 0.0));  // 0: as fast as possible
  }
  int sample_readers() const { return end_caps_.matched_subscriptions(); }
  int clock_readers() const { return clock_.matched_subscriptions(); }

 protected:
  void on_configure(runtime::Parameters& /*params*/) override {
    end_caps_ = create_publisher(runtime::topics::end_cap_sensors);
    clock_ = create_publisher(runtime::topics::clock);
  }

 private:
  runtime::Publisher<msg::EndCapSensors> end_caps_;
  runtime::Publisher<msg::Clock> clock_;
};

// Counts what arrives on a topic and wakes a waiter once `target` have; of robot_state it
// counts the measured instants' estimates (stamp > 0; the warm-up's at t = 0 apart) and keeps
// each robot's last.
template <class Message>
class Counter final : public runtime::Component {
 public:
  Counter(runtime::ComponentContext context, runtime::TopicSpec<Message> spec)
      : Component(std::move(context)), spec_(spec) {}

  void expect(long target) {
    std::lock_guard lock(mutex_);
    count_ = 0;
    target_ = target;
  }
  // Whether the target arrived; gives up once `quiet` passes with nothing new.
  bool wait(std::chrono::milliseconds quiet) {
    std::unique_lock lock(mutex_);
    for (;;) {
      const long before = count_;
      if (arrived_.wait_for(lock, quiet, [&] { return count_ >= target_; })) return true;
      if (count_ == before) return false;
    }
  }
  long count() const {
    std::lock_guard lock(mutex_);
    return count_;
  }
  long warm_up_count() const {
    std::lock_guard lock(mutex_);
    return warm_up_count_;
  }
  SteadyClock::time_point last_arrival() const {
    std::lock_guard lock(mutex_);
    return last_arrival_;
  }
  std::map<std::uint32_t, Message> last() const {
    std::lock_guard lock(mutex_);
    return last_;
  }

 protected:
  void on_configure(runtime::Parameters& /*params*/) override {
    create_subscription(spec_, [this](const Message& m) { on_message(m); });
  }

 private:
  void on_message(const Message& m) {
    std::lock_guard lock(mutex_);
    if constexpr (std::is_same_v<Message, msg::RobotState>) {
      if (runtime::seconds_of(m.stamp()) <= 0.0) {
        ++warm_up_count_;
        return;
      }
      last_[m.robot_id()] = m;
    }
    last_arrival_ = SteadyClock::now();
    if (++count_ == target_) arrived_.notify_all();
  }

  runtime::TopicSpec<Message> spec_;
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  long count_ = 0, target_ = -1, warm_up_count_ = 0;
  SteadyClock::time_point last_arrival_;
  std::map<std::uint32_t, Message> last_;
};

enum class Pass { publish_only, estimator, estimator_and_counter, direct };
constexpr std::array<Pass, 4> kPasses{Pass::publish_only, Pass::estimator,
                                      Pass::estimator_and_counter, Pass::direct};

const char* to_string(Pass pass) {
  switch (pass) {
    case Pass::publish_only:
      return "publish_only";
    case Pass::estimator:
      return "estimator";
    case Pass::estimator_and_counter:
      return "estimator_and_counter";
    case Pass::direct:
      return "direct_no_dds";
  }
  return "?";
}

struct PassResult {
  double wall_s = 0.0, cpu_s = 0.0;
  double publisher_cpu_s = 0.0;  // of it, on the publishing thread (inline deliveries included)
  long published = 0, failed_writes = 0;
  long delivered = -1;  // samples the counting reader got (its pass only)
  long estimates = 0, expected_estimates = 0;
  int degraded_robots = 0;               // robots whose last estimate marks an end cap
  double robot0_error_m = std::nan("");  // robot 0's last estimate from the recorded truth
};

struct Bench {
  Recording rec;
  std::string model;
  int robots = 24;
  long instants = 0;
  runtime::ParticipantConfig participant;
  std::shared_ptr<runtime::Participant> dds;
  std::shared_ptr<runtime::Clock> clock = std::make_shared<runtime::WallClock>();
  runtime::ComponentPtr replay;
  const SensorReplay& out() const { return static_cast<const SensorReplay&>(*replay); }
};

// The mission text `icosa run` would read: one state_estimator for every robot id.
std::string mission_text(const Bench& b) {
  std::string ids, start;
  for (int r = 0; r < b.robots; ++r) {
    ids += fmt::format("{}{}", r == 0 ? "" : ", ", r);
    start += fmt::format("{}{}, {}", r == 0 ? "" : ", ", b.rec.start_x_m,
                         b.rec.start_y_m + kSpacingM * r);
  }
  return fmt::format(
      "domain_id: {}\ncomponents:\n  - type: state_estimator\n    params: {{source: sensors, "
      "robot_ids: [{}], model: {}, start_m: [{}]}}\n",
      b.participant.domain_id, ids, b.model, start);
}

void start(runtime::Component& component) {
  component.configure();
  component.activate();
}

struct Consumer {
  std::unique_ptr<runtime::Container> container;
  runtime::ComponentPtr states, samples;  // Counter<RobotState>, Counter<EndCapSensors>
  Counter<msg::RobotState>& state_counter() const {
    return static_cast<Counter<msg::RobotState>&>(*states);
  }
  Counter<msg::EndCapSensors>* sample_counter() const {
    return samples ? &static_cast<Counter<msg::EndCapSensors>&>(*samples) : nullptr;
  }
};

Consumer start_consumer(const Bench& b, bool count_samples) {
  runtime::ComponentRegistry registry;
  components::register_builtin_components(registry);
  Consumer c;
  c.container = std::make_unique<runtime::Container>(
      runtime::parse_container_config(
          sim::config::YamlField::load_string(mission_text(b), "bench_sensing_dds mission")),
      registry);
  c.container->configure();
  c.container->activate();
  c.states = runtime::make_component<Counter<msg::RobotState>>(
      runtime::ComponentContext{"state_counter", "bench", b.dds, b.clock},
      runtime::topics::robot_state);
  start(*c.states);
  if (count_samples) {
    c.samples = runtime::make_component<Counter<msg::EndCapSensors>>(
        runtime::ComponentContext{"sample_counter", "bench", b.dds, b.clock},
        runtime::topics::end_cap_sensors);
    start(*c.samples);
  }
  return c;
}

template <class Done>
void wait_for(const char* what, const Done& done) {
  const auto deadline = SteadyClock::now() + kWaitLimit;
  while (!done()) {
    if (SteadyClock::now() > deadline) throw std::runtime_error(std::string("no ") + what);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// Before measuring: the writers match exactly this pass's readers, and the whole chain
// answers (the clock at t = 0, which the world too publishes on activation, brings every
// robot's first estimate back; the counter ignores those).
void get_ready(const Bench& b, Pass pass, const Consumer& c) {
  const int sample_readers =
      pass == Pass::estimator ? 1 : (pass == Pass::estimator_and_counter ? 2 : 0);
  const int clock_readers = pass == Pass::publish_only ? 0 : 1;
  wait_for("match of this pass's readers", [&] {
    return b.out().sample_readers() == sample_readers && b.out().clock_readers() == clock_readers;
  });
  if (!c.container) return;
  wait_for("first estimates", [&] {
    b.out().publish_clock(0.0);
    return c.state_counter().warm_up_count() >= b.robots;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // let queued warm-up drain
}

// The instants' samples and clocks as fast as possible, until the last estimate is back.
PassResult measure(const Bench& b, const Consumer& c) {
  PassResult result;
  result.expected_estimates = c.container ? b.robots * b.instants : 0;
  if (c.container) c.state_counter().expect(result.expected_estimates);
  if (c.sample_counter()) c.sample_counter()->expect(-1);
  const double cpu_start = cpu_seconds();
  const double thread_start = cpu_seconds(RUSAGE_THREAD);
  const auto wall_start = SteadyClock::now();
  for (long k = 0; k < b.instants; ++k) {
    const long written = b.out().publish_instant(b.rec, static_cast<std::size_t>(k), b.robots);
    result.published += written;
    result.failed_writes += b.robots * static_cast<long>(b.rec.samples[k].size()) - written;
  }
  auto wall_end = SteadyClock::now();
  result.publisher_cpu_s = cpu_seconds(RUSAGE_THREAD) - thread_start;
  if (c.container) {
    // Short of the target: lost estimates, reported.
    c.state_counter().wait(std::chrono::milliseconds(1000));
    wall_end = std::max(wall_end, c.state_counter().last_arrival());
  }
  result.cpu_s = cpu_seconds() - cpu_start;
  result.wall_s = seconds_between(wall_start, wall_end);
  if (!c.container) return result;
  result.estimates = c.state_counter().count();
  if (c.sample_counter()) result.delivered = c.sample_counter()->count();
  return result;
}

// How the estimates ended: robots with a degraded end cap, robot 0 against the truth.
void judge(const Bench& b, const Consumer& c, PassResult& result) {
  const auto last = c.state_counter().last();
  for (const auto& [id, state] : last) result.degraded_robots += state.degraded_end_caps() != 0;
  const auto zero = last.find(0);
  if (zero == last.end()) return;
  const auto& truth = b.rec.centre_m[static_cast<std::size_t>(b.instants - 1)];
  result.robot0_error_m = std::hypot(zero->second.body_pose().position_m().x() - truth.x,
                                     zero->second.body_pose().position_m().y() - truth.y);
}

// The reference without DDS: the same samples handed to 24 estimators set up as the
// component sets them up, and what the component does at each clock instant (estimate, its
// robot_state message, its health line), with no writer, reader or executor in between.
PassResult run_direct(const Bench& b) {
  namespace sensing = components::sensing;
  const auto model = sim::world::load_model_by_name(b.model);
  std::vector<sensing::estimation::StateEstimator> estimators;
  for (int r = 0; r < b.robots; ++r) {
    const auto setup =
        sensing::headless::estimator_setup(model, sim::sensors::SensorSpec{}, b.rec.start_x_m,
                                           b.rec.start_y_m + kSpacingM * r, true, 9.81);
    estimators.emplace_back(setup.model, setup.mountings, setup.config, setup.initial);
  }
  PassResult result;
  result.expected_estimates = b.robots * b.instants;
  std::optional<msg::RobotState> robot0;
  const double cpu_start = cpu_seconds();
  const auto wall_start = SteadyClock::now();
  for (long k = 0; k < b.instants; ++k) {
    const auto i = static_cast<std::size_t>(k);
    for (int r = 0; r < b.robots; ++r) {
      for (const auto& s : b.rec.samples[i]) estimators[r].add(s);
      result.published += static_cast<long>(b.rec.samples[i].size());
      const auto estimate = estimators[r].estimate_at(b.rec.times_s[i]);
      msg::RobotState state = sensing::state_message(r, estimate);
      result.degraded_robots += !sensing::describe_health(estimate).empty() && k + 1 == b.instants;
      if (r == 0) robot0 = std::move(state);
      ++result.estimates;
    }
  }
  result.wall_s = seconds_between(wall_start, SteadyClock::now());
  result.cpu_s = cpu_seconds() - cpu_start;
  result.publisher_cpu_s = result.cpu_s;
  const auto& truth = b.rec.centre_m[static_cast<std::size_t>(b.instants - 1)];
  result.robot0_error_m = std::hypot(robot0->body_pose().position_m().x() - truth.x,
                                     robot0->body_pose().position_m().y() - truth.y);
  return result;
}

PassResult run_pass(const Bench& b, Pass pass) {
  if (pass == Pass::direct) return run_direct(b);
  Consumer c;
  if (pass != Pass::publish_only) c = start_consumer(b, pass == Pass::estimator_and_counter);
  get_ready(b, pass, c);
  PassResult result = measure(b, c);
  if (c.container) judge(b, c, result);
  for (auto* component : {c.samples.get(), c.states.get()}) {
    if (component != nullptr) component->shutdown();
  }
  if (c.container) c.container->shutdown();
  return result;
}

// Per sim second of one pass, and its JSON.
struct Rates {
  double wall = 0, cpu = 0, samples_per_wall_s = 0, estimates_per_sim_s = 0;
  double publisher_share = 0;  // of the CPU time, the publishing thread's
};

Rates rates_of(const PassResult& r, double seconds) {
  return {r.wall_s / seconds, r.cpu_s / seconds, static_cast<double>(r.published) / r.wall_s,
          static_cast<double>(r.estimates) / seconds, r.publisher_cpu_s / r.cpu_s};
}

nlohmann::json to_json(const PassResult& r, double seconds) {
  const Rates rate = rates_of(r, seconds);
  nlohmann::json j = {{"wall_s", r.wall_s},
                      {"cpu_s", r.cpu_s},
                      {"publisher_thread_cpu_s", r.publisher_cpu_s},
                      {"wall_s_per_sim_s", rate.wall},
                      {"cpu_s_per_sim_s", rate.cpu},
                      {"samples_published", r.published},
                      {"failed_writes", r.failed_writes},
                      {"samples_per_wall_s", rate.samples_per_wall_s}};
  if (r.expected_estimates == 0) return j;
  j.update({{"estimates", r.estimates},
            {"expected_estimates", r.expected_estimates},
            {"lost_estimates", r.expected_estimates - r.estimates},
            {"estimates_per_sim_s", rate.estimates_per_sim_s},
            {"degraded_robots", r.degraded_robots},
            {"robot0_error_m", r.robot0_error_m}});
  if (r.delivered >= 0) {
    j.update({{"samples_delivered", r.delivered}, {"lost_samples", r.published - r.delivered}});
  }
  return j;
}

// The median of f over the rounds' results of one pass.
template <class F>
double median_over(const std::vector<PassResult>& results, const F& f) {
  std::vector<double> values;
  for (const auto& r : results) values.push_back(f(r));
  return bench::median_of(values);
}

// The median over rounds of a pass's figure over the baseline's of the same round.
double median_ratio(const std::vector<PassResult>& pass, const std::vector<PassResult>& base,
                    double PassResult::*field) {
  std::vector<double> ratios;
  for (std::size_t i = 0; i < pass.size(); ++i) ratios.push_back(pass[i].*field / base[i].*field);
  return bench::median_of(ratios);
}

struct Summary {
  std::map<Pass, std::vector<PassResult>> results;
  nlohmann::json json = nlohmann::json::object();
};

void print_pass(Pass pass, const std::vector<PassResult>& r, double seconds, Summary& sum) {
  const auto rate = [&](auto member) {
    return median_over(r, [&](const PassResult& x) { return rates_of(x, seconds).*member; });
  };
  const auto total = [&](auto f) {
    long n = 0;
    for (const auto& x : r) n += f(x);
    return n;
  };
  const long lost_estimates = total([](auto& x) { return x.expected_estimates - x.estimates; });
  const long lost_samples =
      total([](auto& x) { return x.delivered < 0 ? 0 : x.published - x.delivered; });
  const bool consumer = pass != Pass::publish_only;
  fmt::print("{:<22} {:>9.4f} {:>9.4f} {:>8.0f} % {:>11.0f} {:>10} {:>8} {:>8} {:>9} {:>8}\n",
             to_string(pass), rate(&Rates::wall), rate(&Rates::cpu),
             100.0 * rate(&Rates::publisher_share), rate(&Rates::samples_per_wall_s),
             consumer ? fmt::format("{:.1f}", rate(&Rates::estimates_per_sim_s)) : "-",
             consumer ? std::to_string(lost_estimates) : "-",
             pass == Pass::estimator_and_counter ? std::to_string(lost_samples) : "-",
             consumer ? std::to_string(total([](auto& x) { return x.degraded_robots; })) : "-",
             consumer
                 ? fmt::format("{:.3f}", median_over(r, [](auto& x) { return x.robot0_error_m; }))
                 : "-");
  nlohmann::json rounds = nlohmann::json::array();
  for (const auto& x : r) rounds.push_back(to_json(x, seconds));
  sum.json[to_string(pass)] = {{"median_wall_s_per_sim_s", rate(&Rates::wall)},
                               {"median_cpu_s_per_sim_s", rate(&Rates::cpu)},
                               {"median_publisher_thread_share", rate(&Rates::publisher_share)},
                               {"median_samples_per_wall_s", rate(&Rates::samples_per_wall_s)},
                               {"rounds", rounds}};
}

struct Options {
  std::string policy = "config/policies/flop_roll.yaml", out;
  int robots = 24, rounds = 3, domain = -1;
  double seconds = 10.0;
};

void print_summary(const Bench& b, const Options& o, Summary& sum) {
  fmt::print(
      "{} robots x 12 end caps at 100 Hz, {} s of sim time a pass, {} rounds, one process on "
      "CPU 0, domain {}\n",
      b.robots, o.seconds, o.rounds, b.participant.domain_id);
  fmt::print("{:<22} {:>9} {:>9} {:>10} {:>11} {:>10} {:>8} {:>8} {:>9} {:>8}\n", "pass (medians)",
             "wall/sim", "cpu/sim", "pub thread", "samples/s", "est/sim s", "lost est", "lost smp",
             "degraded", "r0 err m");
  for (Pass pass : kPasses) print_pass(pass, sum.results[pass], o.seconds, sum);
  const auto& base = sum.results[Pass::publish_only];
  const auto& est = sum.results[Pass::estimator];
  const auto& direct = sum.results[Pass::direct];
  const double wall_ratio = median_ratio(est, base, &PassResult::wall_s);
  const double cpu_ratio = median_ratio(est, base, &PassResult::cpu_s);
  const double over_direct = median_ratio(est, direct, &PassResult::wall_s);
  const double wall = median_over(est, [&](auto& x) { return x.wall_s / o.seconds; });
  // What DDS and the runtime add to the estimators' own work, per round.
  std::vector<double> added;
  for (std::size_t i = 0; i < est.size(); ++i) {
    added.push_back((est[i].wall_s - direct[i].wall_s) / o.seconds);
  }
  fmt::print("expected estimates: {} per sim s ({} robots x 100 Hz)\n", 100 * b.robots, b.robots);
  fmt::print("estimator over publish only (same round, median): wall {:.2f} x, CPU {:.2f} x\n",
             wall_ratio, cpu_ratio);
  fmt::print(
      "estimator over direct_no_dds: wall {:.2f} x; DDS and the runtime add {:.4f} s wall per "
      "s of sim time (median over rounds)\n",
      over_direct, bench::median_of(added));
  fmt::print(
      "{} robots' end_cap_sensors over Fast DDS into a state_estimator, one core: {:.3f} s "
      "wall per s of sim time ({})\n",
      b.robots, wall, wall < 1.0 ? "real time" : "NOT real time");
  sum.json["estimator_over_publish_only"] = {{"wall", wall_ratio}, {"cpu", cpu_ratio}};
  sum.json["estimator_over_direct_no_dds"] = {{"wall", over_direct}};
  sum.json["dds_and_runtime_wall_s_per_sim_s"] = bench::median_of(added);
  sum.json["expected_estimates_per_sim_s"] = 100 * b.robots;
  sum.json["real_time"] = wall < 1.0;
}

runtime::ParticipantConfig participant_config(const Options& o) {
  runtime::ParticipantConfig config;
  config.domain_id = kDefaultDomain;
  config = runtime::apply_environment(config);
  if (o.domain >= 0) {
    config.domain_id = o.domain;
    config.domain_id_source = "--domain";
  }
  config.name = "bench_sensing_dds";
  runtime::validate(config);
  return config;
}

int run(const Options& o) {
  bench::check_out_folder(o.out);
  pin_to_cpu0();  // before the first Fast DDS thread
  Bench b;
  const auto policy = flop_roll::load_flop_roll_policy(o.policy);
  b.model = policy.model;
  b.robots = o.robots;
  fmt::print(stderr, "[bench] recording one robot's {} s of end-cap samples (flop and roll)\n",
             kRecordedS);
  b.rec = record(policy);
  b.instants = std::lround(o.seconds * 100.0);
  if (b.instants > static_cast<long>(b.rec.times_s.size())) {
    throw std::runtime_error("--seconds is longer than the recording");
  }
  b.participant = participant_config(o);
  b.dds = runtime::Participant::get_or_create(b.participant);
  b.replay = runtime::make_component<SensorReplay>(
      runtime::ComponentContext{"sensor_replay", "bench", b.dds, b.clock});
  start(*b.replay);
  Summary sum;
  for (int round = 0; round < o.rounds; ++round) {
    for (std::size_t i = 0; i < kPasses.size(); ++i) {
      const Pass pass = kPasses[(i + static_cast<std::size_t>(round)) % kPasses.size()];
      sum.results[pass].push_back(run_pass(b, pass));
      const PassResult& r = sum.results[pass].back();
      fmt::print(stderr, "[bench] round {}/{} {:<22} {:.3f} s wall, {:.3f} s CPU, {} estimates\n",
                 round + 1, o.rounds, to_string(pass), r.wall_s, r.cpu_s, r.estimates);
    }
  }
  print_summary(b, o, sum);
  b.replay->shutdown();
  if (o.out.empty()) return 0;
  bench::write_report(o.out, "sensing_dds",
                      {{"robots", o.robots},
                       {"seconds", o.seconds},
                       {"rounds", o.rounds},
                       {"policy", o.policy},
                       {"domain", b.participant.domain_id},
                       {"cpu", 0},
                       {"recording", "one robot's 60 s of flop and roll, replayed for every id"}},
                      sum.json);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app(
      "24 robots' end-cap sensor samples over Fast DDS into a state_estimator component, on one "
      "core: wall and CPU seconds per sim second against publishing alone");
  app.add_option("--policy", o.policy, "flop_roll policy the recorded robot rolls by")
      ->capture_default_str();
  app.add_option("--robots", o.robots, "robot ids the recording is replayed for")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--seconds", o.seconds, "sim time per pass [s] (the recording holds 60)")
      ->check(CLI::Range(0.01, kRecordedS))
      ->capture_default_str();
  app.add_option("--rounds", o.rounds, "rounds of the four passes (their order rotates)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--domain", o.domain,
                 fmt::format("DDS domain id (default: ICOSA_DOMAIN_ID, else {})", kDefaultDomain))
      ->check(CLI::Range(0, runtime::kMaxDomainId));
  app.add_option("--out", o.out, "JSON report");
  CLI11_PARSE(app, argc, argv);
  return bench::run_guarded([&] { return run(o); });
}
