// Ping-pong round-trip latency of icosa::msg::MuscleState through the component runtime
// (components::runtime::Component with create_publisher/create_subscription) versus the raw Fast
// DDS API (DataWriter/DataReader with a DataReaderListener) on the same DomainParticipant and QoS,
// in one process and between two. The binary re-executes itself with --pong for the remote side.
// Blocks of raw and runtime round trips alternate so that machine noise hits both alike.
// Results and method: docs/benchmarks.md.

#include <fmt/core.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <ctime>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <tuple>
#include <vector>

#include "bench/bench_support.hpp"
#include "components/runtime/clock.hpp"
#include "components/runtime/component.hpp"
#include "components/runtime/dds_qos.hpp"
#include "components/runtime/message_traits.hpp"
#include "components/runtime/participant.hpp"
#include "components/runtime/termination_signal.hpp"
#include "components/runtime/topics.hpp"
#include "components/security/security_init.hpp"

namespace icosa::bench {
namespace {

namespace dds = eprosima::fastdds::dds;
using components::runtime::QosPreset;
using msg::MuscleState;
using SteadyClock = std::chrono::steady_clock;

enum class Mode { in_process, two_process };
enum class Path { raw, runtime };
constexpr std::array<Mode, 2> kModes{Mode::in_process, Mode::two_process};

const char* to_string(Mode mode) { return mode == Mode::in_process ? "in_process" : "two_process"; }
const char* to_string(Path path) { return path == Path::raw ? "raw" : "runtime"; }

// Every (mode, path) pair has its own ping and pong topics, so no ponger answers a ping meant
// for another pair (in particular the child's pongers never see in-process pings).
struct PingPongTopics {
  std::string_view ping;
  std::string_view pong;
};

PingPongTopics topic_names(Mode mode, Path path) {
  if (mode == Mode::in_process) {
    return path == Path::raw
               ? PingPongTopics{"bench/latency/in/raw_ping", "bench/latency/in/raw_pong"}
               : PingPongTopics{"bench/latency/in/rt_ping", "bench/latency/in/rt_pong"};
  }
  return path == Path::raw ? PingPongTopics{"bench/latency/x/raw_ping", "bench/latency/x/raw_pong"}
                           : PingPongTopics{"bench/latency/x/rt_ping", "bench/latency/x/rt_pong"};
}

// The sequence number rides in stamp: robot_id is the key, and a new key per sample would
// make a new instance per sample.
std::uint64_t sequence_of(const MuscleState& sample) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(sample.stamp().sec())) << 32) |
         sample.stamp().nanosec();
}

void set_sequence(MuscleState& sample, std::uint64_t sequence) {
  sample.stamp().sec(static_cast<std::int32_t>(static_cast<std::uint32_t>(sequence >> 32)));
  sample.stamp().nanosec(static_cast<std::uint32_t>(sequence & 0xffffffffu));
}

MuscleState make_ping() {
  MuscleState ping;
  ping.robot_id(3);
  for (std::size_t i = 0; i < ping.rest_lengths_m().size(); ++i) {
    ping.rest_lengths_m()[i] = 0.9186 - 0.001 * static_cast<double>(i);
    ping.lengths_m()[i] = 0.9186 + 0.002 * static_cast<double>(i);
    ping.tensions_n()[i] = 1000.0 * (ping.lengths_m()[i] - ping.rest_lengths_m()[i]);
  }
  return ping;
}

// Where a pinger's replies land; the measuring thread sleeps here until the reply to its ping
// arrives. Both paths use the same box, so its wake-up cost is common to both.
class ReplyBox {
 public:
  void deliver(std::uint64_t sequence) {
    {
      std::lock_guard lock(mutex_);
      latest_ = std::max(latest_, sequence);
    }
    ready_.notify_one();
  }

  // A late reply to an earlier, timed-out ping has a smaller sequence and does not count.
  bool wait_for(std::uint64_t sequence, std::chrono::nanoseconds timeout) {
    std::unique_lock lock(mutex_);
    return ready_.wait_for(lock, timeout, [&] { return latest_ >= sequence; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::uint64_t latest_ = 0;
};

// What the measuring loop needs from either path.
class Pinger {
 public:
  virtual ~Pinger() = default;
  virtual bool send(const MuscleState& ping) = 0;
  // Readers matched by the ping writer (the ponger's, once discovery is done).
  virtual int matched_readers() const = 0;
  ReplyBox& replies() { return replies_; }

 protected:
  ReplyBox replies_;
};

// ---- (a) the component runtime ----

// Pinger first among the bases: the Component part (and with it the subscription that
// delivers into replies_) is destroyed before the box.
class RuntimePinger final : public Pinger, public components::runtime::Component {
 public:
  RuntimePinger(components::runtime::ComponentContext context,
                components::runtime::TopicSpec<MuscleState> ping,
                components::runtime::TopicSpec<MuscleState> pong)
      : Component(std::move(context)), ping_spec_(ping), pong_spec_(pong) {}

  // From the measuring thread, not a callback: safe here because the benchmark stops sending
  // before it shuts the component down.
  bool send(const MuscleState& ping) override { return ping_.publish(ping); }
  int matched_readers() const override { return ping_.matched_subscriptions(); }

 protected:
  void on_configure(components::runtime::Parameters& /*params*/) override {
    ping_ = create_publisher(ping_spec_);
    create_subscription(pong_spec_,
                        [this](const MuscleState& pong) { replies_.deliver(sequence_of(pong)); });
  }

 private:
  components::runtime::TopicSpec<MuscleState> ping_spec_;
  components::runtime::TopicSpec<MuscleState> pong_spec_;
  components::runtime::Publisher<MuscleState> ping_;
};

class RuntimePonger final : public components::runtime::Component {
 public:
  RuntimePonger(components::runtime::ComponentContext context,
                components::runtime::TopicSpec<MuscleState> ping,
                components::runtime::TopicSpec<MuscleState> pong)
      : Component(std::move(context)), ping_spec_(ping), pong_spec_(pong) {}

 protected:
  void on_configure(components::runtime::Parameters& /*params*/) override {
    pong_ = create_publisher(pong_spec_);
    create_subscription(ping_spec_, [this](const MuscleState& ping) { pong_.publish(ping); });
  }

 private:
  components::runtime::TopicSpec<MuscleState> ping_spec_;
  components::runtime::TopicSpec<MuscleState> pong_spec_;
  components::runtime::Publisher<MuscleState> pong_;
};

// ---- (b) the raw Fast DDS API, on the same native DomainParticipant ----

// The raw path's own DDS publisher, subscriber and topics, made directly on
// participant.native(); with the participant's partitions so both paths see the same peers.
class RawEndpoints {
 public:
  explicit RawEndpoints(components::runtime::Participant& participant)
      : native_(participant.native()) {
    // Registering through the runtime keeps one registration of the type per participant,
    // whichever path comes first.
    participant.register_type(dds::TypeSupport(new msg::MuscleStatePubSubType()));
    dds::PublisherQos publisher_qos = dds::PUBLISHER_QOS_DEFAULT;
    dds::SubscriberQos subscriber_qos = dds::SUBSCRIBER_QOS_DEFAULT;
    for (const auto& partition : participant.config().partitions) {
      publisher_qos.partition().push_back(partition.c_str());
      subscriber_qos.partition().push_back(partition.c_str());
    }
    publisher_ = native_->create_publisher(publisher_qos);
    subscriber_ = native_->create_subscriber(subscriber_qos);
    if (publisher_ == nullptr || subscriber_ == nullptr) {
      throw std::runtime_error("raw: cannot create a publisher or subscriber");
    }
  }

  ~RawEndpoints() {
    // Writers and readers are gone by now (RawPinger/RawPonger delete theirs).
    native_->delete_publisher(publisher_);
    native_->delete_subscriber(subscriber_);
    for (auto* topic : topics_) native_->delete_topic(topic);
  }
  RawEndpoints(const RawEndpoints&) = delete;
  RawEndpoints& operator=(const RawEndpoints&) = delete;

  dds::DataWriter* make_writer(std::string_view topic_name, QosPreset qos) {
    auto* writer =
        publisher_->create_datawriter(make_topic(topic_name), components::runtime::writer_qos(qos));
    if (writer == nullptr) throw std::runtime_error("raw: cannot create a writer");
    return writer;
  }

  dds::DataReader* make_reader(std::string_view topic_name, QosPreset qos,
                               dds::DataReaderListener* listener) {
    // The same status mask as the runtime's subscriptions: only data_available.
    auto* reader =
        subscriber_->create_datareader(make_topic(topic_name), components::runtime::reader_qos(qos),
                                       listener, dds::StatusMask::data_available());
    if (reader == nullptr) throw std::runtime_error("raw: cannot create a reader");
    return reader;
  }

  void delete_writer(dds::DataWriter* writer) { publisher_->delete_datawriter(writer); }
  void delete_reader(dds::DataReader* reader) {
    reader->set_listener(nullptr);
    subscriber_->delete_datareader(reader);
  }

 private:
  // In one process the pinger and the ponger share a topic.
  dds::Topic* make_topic(std::string_view name) {
    for (auto* topic : topics_) {
      if (topic->get_name() == name) return topic;
    }
    auto* topic = native_->create_topic(std::string(name), msg::MuscleStatePubSubType().getName(),
                                        dds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) throw std::runtime_error("raw: cannot create topic " + std::string(name));
    topics_.push_back(topic);
    return topic;
  }

  dds::DomainParticipant* native_;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::vector<dds::Topic*> topics_;
};

class RawPinger final : public Pinger, public dds::DataReaderListener {
 public:
  RawPinger(RawEndpoints& endpoints, PingPongTopics topics, QosPreset qos)
      : endpoints_(endpoints),
        writer_(endpoints.make_writer(topics.ping, qos)),
        reader_(endpoints.make_reader(topics.pong, qos, this)) {}
  ~RawPinger() override {
    endpoints_.delete_reader(reader_);
    endpoints_.delete_writer(writer_);
  }

  bool send(const MuscleState& ping) override {
    return writer_->write(const_cast<MuscleState*>(&ping));
  }
  int matched_readers() const override {
    dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

  void on_data_available(dds::DataReader* reader) override {
    MuscleState pong;
    dds::SampleInfo info;
    while (reader->take_next_sample(&pong, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) replies_.deliver(sequence_of(pong));
    }
  }

 private:
  RawEndpoints& endpoints_;
  dds::DataWriter* writer_;
  dds::DataReader* reader_;
};

class RawPonger final : public dds::DataReaderListener {
 public:
  RawPonger(RawEndpoints& endpoints, PingPongTopics topics, QosPreset qos)
      : endpoints_(endpoints),
        writer_(endpoints.make_writer(topics.pong, qos)),
        reader_(endpoints.make_reader(topics.ping, qos, this)) {}
  ~RawPonger() override {
    endpoints_.delete_reader(reader_);
    endpoints_.delete_writer(writer_);
  }
  RawPonger(const RawPonger&) = delete;
  RawPonger& operator=(const RawPonger&) = delete;

  void on_data_available(dds::DataReader* reader) override {
    MuscleState ping;
    dds::SampleInfo info;
    while (reader->take_next_sample(&ping, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) writer_->write(&ping);
    }
  }

 private:
  RawEndpoints& endpoints_;
  dds::DataWriter* writer_;
  dds::DataReader* reader_;
};

// ---- one process's side: its participant and whichever pingers and pongers it hosts ----

class Side {
 public:
  Side(const components::runtime::ParticipantConfig& config, QosPreset qos)
      : qos_(qos),
        participant_(components::runtime::Participant::get_or_create(config)),
        clock_(std::make_shared<components::runtime::WallClock>()),
        raw_(*participant_) {}

  Side(const Side&) = delete;
  Side& operator=(const Side&) = delete;

  Pinger& add_pinger(Mode mode, Path path) {
    const PingPongTopics topics = topic_names(mode, path);
    if (path == Path::raw) {
      raw_pingers_.push_back(std::make_unique<RawPinger>(raw_, topics, qos_));
      return *raw_pingers_.back();
    }
    auto component = components::runtime::make_component<RuntimePinger>(
        context(std::string("pinger_") + to_string(mode)), spec(topics.ping), spec(topics.pong));
    auto& pinger = static_cast<RuntimePinger&>(*component);
    start(std::move(component));
    return pinger;
  }

  void add_ponger(Mode mode, Path path) {
    const PingPongTopics topics = topic_names(mode, path);
    if (path == Path::raw) {
      raw_pongers_.push_back(std::make_unique<RawPonger>(raw_, topics, qos_));
      return;
    }
    start(components::runtime::make_component<RuntimePonger>(
        context(std::string("ponger_") + to_string(mode)), spec(topics.ping), spec(topics.pong)));
  }

 private:
  components::runtime::TopicSpec<MuscleState> spec(std::string_view name) const {
    return components::runtime::TopicSpec<MuscleState>{name, qos_};
  }
  components::runtime::ComponentContext context(std::string name) const {
    return components::runtime::ComponentContext{std::move(name), "bench", participant_, clock_};
  }
  void start(components::runtime::ComponentPtr component) {
    component->configure();
    component->activate();
    components_.push_back(std::move(component));
  }

  QosPreset qos_;
  std::shared_ptr<components::runtime::Participant> participant_;
  std::shared_ptr<components::runtime::Clock> clock_;
  RawEndpoints raw_;
  // Destroyed bottom up: components, raw readers/writers, the raw publisher/subscriber and
  // topics, then the participant.
  std::vector<std::unique_ptr<RawPinger>> raw_pingers_;
  std::vector<std::unique_ptr<RawPonger>> raw_pongers_;
  std::vector<components::runtime::ComponentPtr> components_;
};

// ---- measuring ----

struct Series {
  std::vector<double> round_trips_us;
  int lost = 0;
};

nlohmann::json to_json(const Series& series) {
  nlohmann::json json = to_json(summarize(series.round_trips_us), "_us");
  json["lost"] = series.lost;
  return json;
}

class PingLoop {
 public:
  explicit PingLoop(std::chrono::nanoseconds timeout) : ping_(make_ping()), timeout_(timeout) {}

  // One round trip: write, then sleep until the reply with this sequence arrives.
  // Returns the round trip in microseconds, or a negative value when the reply was lost.
  double round_trip(Pinger& pinger) {
    set_sequence(ping_, ++sequence_);
    const auto start = SteadyClock::now();
    if (!pinger.send(ping_)) return -1;
    if (!pinger.replies().wait_for(sequence_, timeout_)) return -1;
    return std::chrono::duration<double, std::micro>(SteadyClock::now() - start).count();
  }

  // Waits until `pinger` has matched a reader and then answered `count` pings in a row (the
  // reply path may match later than the ping path).
  void warm_up(Pinger& pinger, int count, const std::string& label,
               const std::function<bool()>& peer_alive) {
    const auto deadline = SteadyClock::now() + std::chrono::seconds(30);
    auto check = [&](const char* waiting_for) {
      if (!peer_alive()) throw std::runtime_error("the pong process exited early");
      if (SteadyClock::now() > deadline) {
        throw std::runtime_error(label + ": no " + waiting_for + " within 30 s");
      }
    };
    while (pinger.matched_readers() < 1) {
      check("matched reader");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const auto saved_timeout = timeout_;
    timeout_ = std::chrono::milliseconds(100);
    for (int in_a_row = 0; in_a_row < std::max(count, 1);) {
      check("replies");
      in_a_row = round_trip(pinger) >= 0 ? in_a_row + 1 : 0;
    }
    timeout_ = saved_timeout;
  }

  std::size_t serialized_bytes() const {
    return MuscleState::getCdrSerializedSize(ping_) + 4;  // + encapsulation header
  }

 private:
  MuscleState ping_;
  std::uint64_t sequence_ = 0;
  std::chrono::nanoseconds timeout_;
};

struct Options {
  int rounds = 50000;
  int block = 200;
  int warmup = 1000;
  int domain = -1;
  std::string qos = "sensor_data";
  std::string mode = "both";
  std::string out;
  double timeout_ms = 200;
  bool pong = false;
  int parent = 0;
  std::string security_dir;  // secured: identities bench_ping / bench_pong from this folder
  int security_pairs = 0;    // > 0: compare secured with unsecured runs, this many pairs
};

QosPreset parse_qos(const std::string& name) {
  return name == "command" ? QosPreset::command : QosPreset::sensor_data;
}

components::runtime::ParticipantConfig participant_config(const Options& options,
                                                          std::string name) {
  components::runtime::ParticipantConfig config;
  if (!options.security_dir.empty()) {
    config.security =
        components::runtime::SecurityConfig{options.security_dir, name, "--security-dir"};
  }
  config.domain_id = 199;  // Out of the way of the tests' domains.
  config = components::runtime::apply_environment(config);
  if (options.domain >= 0) {
    config.domain_id = options.domain;
    config.domain_id_source = "--domain";
  }
  config.name = std::move(name);
  components::runtime::validate(config);
  return config;
}

// The child: both two-process pongers, until SIGTERM (or the parent's death).
int run_pong(const Options& options) {
  components::runtime::block_termination_signals();  // Before Fast DDS starts threads.
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (options.parent != 0 && getppid() != options.parent) return 0;  // Parent already gone.
  Side side(participant_config(options, "bench_latency_pong"), parse_qos(options.qos));
  side.add_ponger(Mode::two_process, Path::raw);
  side.add_ponger(Mode::two_process, Path::runtime);
  fmt::print(stderr, "[pong] ready (pid {})\n", getpid());
  components::runtime::wait_for_termination(std::nullopt);
  return 0;
}

int run_ping(const Options& options) {
  const QosPreset qos = parse_qos(options.qos);
  std::vector<Mode> modes;
  for (Mode mode : kModes) {
    if (options.mode == "both" ||
        options.mode == (mode == Mode::in_process ? "in-process" : "two-process")) {
      modes.push_back(mode);
    }
  }
  const components::runtime::ParticipantConfig config =
      participant_config(options, "bench_latency_ping");
  // Fail before measuring, not after, when the results could not be written.
  check_out_folder(options.out);
  const bool two_process = std::find(modes.begin(), modes.end(), Mode::two_process) != modes.end();

  std::unique_ptr<SelfProcess> child;
  if (two_process) {
    std::vector<std::string> arguments{"bench_runtime_latency",
                                       "--pong",
                                       "--domain",
                                       std::to_string(config.domain_id),
                                       "--qos",
                                       options.qos,
                                       "--parent",
                                       std::to_string(getpid())};
    // Secured, the pong side authenticates with its own identity from the same folder.
    if (!options.security_dir.empty()) {
      arguments.insert(arguments.end(), {"--security-dir", options.security_dir});
    }
    child = std::make_unique<SelfProcess>(arguments);
  }
  auto peer_alive = [&] { return !child || child->alive(); };

  fmt::print(stderr, "[bench] domain {} ({}), qos {}, {} rounds per path and mode, blocks of {}\n",
             config.domain_id, config.domain_id_source, options.qos, options.rounds, options.block);
  auto side = std::make_unique<Side>(config, qos);
  std::array<std::array<Pinger*, 2>, 2> pingers{};
  for (Mode mode : modes) {
    if (mode == Mode::in_process) {
      side->add_ponger(mode, Path::raw);
      side->add_ponger(mode, Path::runtime);
    }
    for (Path path : {Path::raw, Path::runtime}) {
      pingers[static_cast<int>(mode)][static_cast<int>(path)] = &side->add_pinger(mode, path);
    }
  }

  PingLoop loop(std::chrono::microseconds(static_cast<std::int64_t>(options.timeout_ms * 1000)));
  for (Mode mode : modes) {
    for (Path path : {Path::raw, Path::runtime}) {
      const std::string label = std::string(to_string(mode)) + "/" + to_string(path);
      fmt::print(stderr, "[bench] waiting for {} to match and warm up ({} round trips)\n", label,
                 options.warmup);
      loop.warm_up(*pingers[static_cast<int>(mode)][static_cast<int>(path)], options.warmup, label,
                   peer_alive);
    }
  }

  // series[mode][path]; block_ratios[mode]: runtime/raw of the medians of adjacent blocks.
  std::array<std::array<Series, 2>, 2> series;
  std::array<std::vector<double>, 2> block_ratios;
  const int repetitions = (options.rounds + options.block - 1) / options.block;
  const auto started = SteadyClock::now();
  for (int repetition = 0; repetition < repetitions; ++repetition) {
    const int count = std::min(options.block, options.rounds - repetition * options.block);
    for (Mode mode : modes) {
      std::array<double, 2> block_median{};
      // Alternate which path goes first, so neither always follows the other's traffic.
      const std::array<Path, 2> order = repetition % 2 == 0
                                            ? std::array<Path, 2>{Path::raw, Path::runtime}
                                            : std::array<Path, 2>{Path::runtime, Path::raw};
      for (Path path : order) {
        Series& out = series[static_cast<int>(mode)][static_cast<int>(path)];
        Pinger& pinger = *pingers[static_cast<int>(mode)][static_cast<int>(path)];
        std::vector<double> block;
        block.reserve(static_cast<std::size_t>(count));
        for (int i = 0; i < count; ++i) {
          const double round_trip = loop.round_trip(pinger);
          if (round_trip < 0) {
            ++out.lost;
          } else {
            block.push_back(round_trip);
          }
        }
        out.round_trips_us.insert(out.round_trips_us.end(), block.begin(), block.end());
        block_median[static_cast<int>(path)] = median_of(block);  // NaN when all were lost
      }
      block_ratios[static_cast<int>(mode)].push_back(block_median[1] / block_median[0]);
    }
    if (!peer_alive()) throw std::runtime_error("the pong process exited during the measurement");
    if ((repetition + 1) % std::max(1, repetitions / 10) == 0 || repetition + 1 == repetitions) {
      std::string line = fmt::format("[bench] block {}/{}", repetition + 1, repetitions);
      for (Mode mode : modes) {
        const auto& ratios = block_ratios[static_cast<int>(mode)];
        line += fmt::format("  {}: last ratio {:.3f}", to_string(mode), ratios.back());
      }
      fmt::print(stderr, "{}\n", line);
    }
  }
  const double measure_s = std::chrono::duration<double>(SteadyClock::now() - started).count();
  const std::size_t message_bytes = loop.serialized_bytes();

  side.reset();
  if (child) child->stop();

  nlohmann::json results = nlohmann::json::object();
  fmt::print("MuscleState ping-pong round trip, qos {}, {} B serialized, {} rounds per cell\n",
             options.qos, message_bytes, options.rounds);
  fmt::print("{:<12} {:<8} {:>10} {:>10} {:>10} {:>6}\n", "mode", "path", "median_us", "p99_us",
             "mean_us", "lost");
  for (Mode mode : modes) {
    const Series& raw_series = series[static_cast<int>(mode)][0];
    const Series& rt_series = series[static_cast<int>(mode)][1];
    const Summary raw = summarize(raw_series.round_trips_us);
    const Summary rt = summarize(rt_series.round_trips_us);
    for (const auto& [path, summary, lost] : {std::tuple{Path::raw, raw, raw_series.lost},
                                              std::tuple{Path::runtime, rt, rt_series.lost}}) {
      fmt::print("{:<12} {:<8} {:>10.2f} {:>10.2f} {:>10.2f} {:>6}\n", to_string(mode),
                 to_string(path), summary.median, summary.p99, summary.mean, lost);
    }
    const Summary ratios = summarize(block_ratios[static_cast<int>(mode)]);
    const double ratio_median = rt.median / raw.median;
    const double ratio_p99 = rt.p99 / raw.p99;
    fmt::print(
        "{:<12} ratio runtime/raw: median {:.3f}, p99 {:.3f}; per block pair: median {:.3f} "
        "(p10 {:.3f}, p90 {:.3f})\n",
        to_string(mode), ratio_median, ratio_p99, ratios.median, ratios.p10, ratios.p90);
    results[to_string(mode)] = {
        {"raw", to_json(raw_series)},
        {"runtime", to_json(rt_series)},
        {"ratio_median", ratio_median},
        {"ratio_p99", ratio_p99},
        {"block_pair_ratio", {{"median", ratios.median}, {"p10", ratios.p10}, {"p90", ratios.p90}}},
    };
  }
  fmt::print(stderr, "[bench] measured in {:.1f} s\n", measure_s);

  if (!options.out.empty()) {
    const nlohmann::json report_config = {{"message", "icosa::msg::MuscleState"},
                                          {"serialized_bytes", message_bytes},
                                          {"qos", options.qos},
                                          {"rounds", options.rounds},
                                          {"block", options.block},
                                          {"warmup", options.warmup},
                                          {"timeout_ms", options.timeout_ms},
                                          {"domain", config.domain_id}};
    write_report(options.out, "runtime_latency", report_config,
                 {{"measure_s", measure_s}, {"results", results}});
  }
  return 0;
}

}  // namespace
}  // namespace icosa::bench

namespace icosa::bench {
namespace {

// Secured against unsecured: the benchmark run again as a child, alternately plain and with
// DDS Security (fresh identities in a temporary folder), `pairs` times; the ratio of the
// runtime path's median round trip, secured/unsecured, per mode and pair.
int run_security_comparison(const Options& options) {
  check_out_folder(options.out);
  char pattern[] = "/tmp/icosa_bench_security_XXXXXX";
  if (mkdtemp(pattern) == nullptr) throw std::runtime_error("mkdtemp failed");
  const std::filesystem::path dir(pattern);
  components::security::SecurityInitOptions keys;
  keys.dir = dir / "keys";
  keys.participants = {"bench_latency_ping", "bench_latency_pong"};
  keys.commanders = keys.participants;
  keys.valid_from = std::chrono::system_clock::now() - std::chrono::minutes(5);
  keys.valid_until = keys.valid_from + std::chrono::hours(24);
  components::security::init_security(keys);

  char self[4096] = {};
  if (readlink("/proc/self/exe", self, sizeof(self) - 1) <= 0) {
    throw std::runtime_error("cannot find this benchmark's binary");
  }
  const auto run_child = [&](bool secured, int pair) {
    const std::filesystem::path out =
        dir / ((secured ? "secured_" : "plain_") + std::to_string(pair) + ".json");
    std::string command = std::string(self) + " --rounds " + std::to_string(options.rounds) +
                          " --block " + std::to_string(options.block) + " --warmup " +
                          std::to_string(options.warmup) + " --qos " + options.qos + " --mode " +
                          options.mode + " --out " + out.string();
    if (options.domain >= 0) command += " --domain " + std::to_string(options.domain);
    if (secured) command += " --security-dir " + keys.dir.string();
    fmt::print(stderr, "[bench] pair {}/{}: {}\n", pair + 1, options.security_pairs,
               secured ? "secured" : "unsecured");
    if (std::system((command + " > /dev/null").c_str()) != 0) {
      throw std::runtime_error("the " + std::string(secured ? "secured" : "unsecured") +
                               " run failed: " + command);
    }
    std::ifstream in(out);
    return nlohmann::json::parse(in)["results"];
  };

  nlohmann::json pairs = nlohmann::json::array();
  std::map<std::string, std::vector<double>> ratios;
  for (int pair = 0; pair < options.security_pairs; ++pair) {
    // Alternate which goes first, so that drifts in machine load reach both equally.
    const bool secured_first = pair % 2 == 1;
    nlohmann::json first = run_child(secured_first, pair);
    nlohmann::json second = run_child(!secured_first, pair);
    const nlohmann::json& plain = secured_first ? second : first;
    const nlohmann::json& secured = secured_first ? first : second;
    nlohmann::json row = nlohmann::json::object();
    for (const auto& [mode, result] : plain.items()) {
      const double plain_us = result["runtime"]["median_us"];
      const double secured_us = secured[mode]["runtime"]["median_us"];
      ratios[mode].push_back(secured_us / plain_us);
      row[mode] = {{"unsecured_median_us", plain_us},
                   {"secured_median_us", secured_us},
                   {"ratio", secured_us / plain_us}};
    }
    pairs.push_back(row);
  }
  std::filesystem::remove_all(dir);

  fmt::print(
      "Secured (DDS Security: PKI-DH, access control, AES-GCM) / unsecured median round "
      "trip, runtime path, qos {}, {} rounds per run\n",
      options.qos, options.rounds);
  fmt::print("{:<12} {:>6} {:>16} {:>16} {:>8}\n", "mode", "pair", "unsecured_us", "secured_us",
             "ratio");
  for (std::size_t pair = 0; pair < pairs.size(); ++pair) {
    for (const auto& [mode, row] : pairs[pair].items()) {
      fmt::print("{:<12} {:>6} {:>16.2f} {:>16.2f} {:>8.3f}\n", mode, pair + 1,
                 row["unsecured_median_us"].get<double>(), row["secured_median_us"].get<double>(),
                 row["ratio"].get<double>());
    }
  }
  nlohmann::json summary = nlohmann::json::object();
  for (const auto& [mode, values] : ratios) {
    summary[mode] = {{"median_ratio", median_of(values)}};
    fmt::print("{:<12} median ratio secured/unsecured over {} pairs: {:.3f}\n", mode, values.size(),
               median_of(values));
  }
  if (!options.out.empty()) {
    write_report(
        options.out, "runtime_latency_security",
        {{"qos", options.qos}, {"rounds", options.rounds}, {"pairs", options.security_pairs}},
        {{"pairs", pairs}, {"summary", summary}});
  }
  return 0;
}

}  // namespace
}  // namespace icosa::bench

int main(int argc, char** argv) {
  using namespace icosa::bench;
  Options options;
  CLI::App app{
      "Ping-pong round-trip latency of MuscleState: the icosa component runtime against the raw "
      "Fast DDS API on the same participant and QoS, in one process and between two."};
  app.add_option("--rounds", options.rounds, "Measured round trips per mode and path")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  app.add_option("--block", options.block,
                 "Round trips per block; raw and runtime blocks alternate")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  app.add_option("--warmup", options.warmup, "Unmeasured round trips per path before measuring")
      ->check(CLI::Range(0, std::numeric_limits<int>::max()))
      ->capture_default_str();
  app.add_option("--domain", options.domain, "DDS domain id (default: ICOSA_DOMAIN_ID, else 199)")
      ->check(CLI::Range(0, icosa::components::runtime::kMaxDomainId));
  app.add_option("--qos", options.qos,
                 "QoS preset of both paths: sensor_data (best effort) or command (reliable)")
      ->check(CLI::IsMember({"sensor_data", "command"}))
      ->capture_default_str();
  app.add_option("--mode", options.mode, "Which modes to measure")
      ->check(CLI::IsMember({"both", "in-process", "two-process"}))
      ->capture_default_str();
  app.add_option("--timeout-ms", options.timeout_ms, "A reply later than this counts as lost")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  app.add_option("--out", options.out, "Also write the results to this JSON file");
  app.add_option("--security-dir", options.security_dir,
                 "Run secured: DDS Security with the identities bench_latency_ping and "
                 "bench_latency_pong from this folder (icosa security init)");
  app.add_option("--security-pairs", options.security_pairs,
                 "Compare secured with unsecured: this many pairs of runs, alternating")
      ->check(CLI::Range(1, 100));
  // Internal: how the benchmark starts its own pong process.
  app.add_flag("--pong", options.pong)->group("");
  app.add_option("--parent", options.parent)->group("");
  CLI11_PARSE(app, argc, argv);

  return run_guarded([&] {
    if (options.security_pairs > 0) return run_security_comparison(options);
    return options.pong ? run_pong(options) : run_ping(options);
  });
}
