// Planning time per query on the mission map (config/worlds/poi_field.yaml's obstacles,
// inflated as the mission's router does): RRTConnect (with shortcutting) against RRT* with a
// time budget, the baseline measured in the same run. Queries are random free start/goal
// pairs that are not in sight of each other (those need no planner), the same for both.
//   build/bench/bench_routing_speed --queries 200 --out runs/routing_speed.json
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <random>

#include "bench/bench_support.hpp"
#include "coordination/routing/path_planner.hpp"
#include "sim/world/world_file.hpp"

namespace {

using namespace icosa;
using coordination::domains::Vec2;

struct Query {
  Vec2 start, goal;
};

int run(int argc, char** argv) {
  CLI::App app("Planning time per query on the mission map: RRTConnect against RRT*");
  std::string world = "config/worlds/poi_field.yaml", out;
  int queries = 200;
  double margin = 0.3, star_budget = 0.1;
  app.add_option("--world", world, "world file with the obstacles")->capture_default_str();
  app.add_option("--queries", queries, "start/goal pairs")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--margin", margin, "inflation beyond the robot's radius [m]")
      ->capture_default_str();
  app.add_option("--star-budget", star_budget, "RRT* time budget per query [s]")
      ->capture_default_str();
  app.add_option("--out", out, "JSON report");
  CLI11_PARSE(app, argc, argv);
  bench::check_out_folder(out);

  const sim::world::WorldSpec spec = sim::world::load_world(world);
  const double inflation = coordination::routing::robot_footprint_radius(spec) + margin;
  const coordination::routing::ObstacleMap map({0, 0, 30, 30}, sim::world::world_obstacles(spec),
                                               inflation);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> coordinate(0.0, 30.0);
  std::vector<Query> pairs;
  while (static_cast<int>(pairs.size()) < queries) {
    const Vec2 a{coordinate(rng), coordinate(rng)}, b{coordinate(rng), coordinate(rng)};
    if (map.point_free(a) && map.point_free(b) && !map.segment_free(a, b)) pairs.push_back({a, b});
  }
  coordination::routing::seed_ompl(1);

  nlohmann::json results = nlohmann::json::object();
  double baseline_median = 0.0;
  for (const auto kind : {coordination::routing::PlannerKind::rrt_connect,
                          coordination::routing::PlannerKind::rrt_star}) {
    coordination::routing::PlannerSettings settings;
    settings.kind = kind;
    settings.time_budget_s =
        kind == coordination::routing::PlannerKind::rrt_star ? star_budget : 1.0;
    std::vector<double> times_ms, lengths;
    int failed = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const auto result =
          coordination::routing::plan_path(map, pairs[i].start, pairs[i].goal, settings, i + 1);
      if (result.status != coordination::routing::PlanStatus::found) {
        ++failed;
        continue;
      }
      times_ms.push_back(1e3 * result.planning_time_s);
      lengths.push_back(result.length_m /
                        coordination::domains::distance(pairs[i].start, pairs[i].goal));
    }
    const bench::Summary time = bench::summarize(times_ms);
    const bench::Summary detour = bench::summarize(lengths);
    if (kind == coordination::routing::PlannerKind::rrt_connect) baseline_median = time.median;
    const std::string name = coordination::routing::planner_kind_name(kind);
    fmt::print(
        "{:<12} median {:8.3f} ms  p90 {:8.3f} ms  max {:8.3f} ms  length/straight median {:.3f}  "
        "failed {}  time ratio to rrt_connect {:.1f}\n",
        name, time.median, time.p90, time.max, detour.median, failed,
        time.median / baseline_median);
    results[name] = {{"time", bench::to_json(time, "_ms")},
                     {"length_over_straight", bench::to_json(detour)},
                     {"failed", failed},
                     {"time_ratio_to_rrt_connect", time.median / baseline_median}};
  }
  if (!out.empty()) {
    bench::write_report(out, "routing_speed",
                        {{"world", world},
                         {"queries", queries},
                         {"inflation_m", inflation},
                         {"star_budget_s", star_budget}},
                        {{"results", results}});
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return icosa::bench::run_guarded([&] { return run(argc, argv); });
}
