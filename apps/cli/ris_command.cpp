#include "apps/cli/ris_command.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli/cli_common.hpp"
#include "coordination/domains/poi_layout.hpp"
#include "coordination/experiments/gnuplot_plot.hpp"
#include "coordination/rewards/reward_kind.hpp"
#include "coordination/ris/bar_ris.hpp"
#include "coordination/ris/poi_ris.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::apps::cli {
namespace {

coordination::rewards::RewardKind reward_from(const std::string& name) {
  try {
    return coordination::rewards::reward_kind_from_string(name);
  } catch (const std::invalid_argument& error) {
    throw sim::config::ConfigError(std::string("--reward: ") + error.what());
  }
}

// ---- icosa ris bar ---------------------------------------------------------------------

struct BarOptions {
  std::size_t days = 7;
  double capacity = 4.0;
  std::string reward = "D";
  std::string out_dir;
};

std::vector<std::string> day_labels(std::size_t days) {
  if (days == 7) return {"M", "T", "W", "Th", "F", "S", "Su"};
  std::vector<std::string> labels;
  for (std::size_t d = 0; d < days; ++d) labels.push_back("d" + std::to_string(d + 1));
  return labels;
}

int run_bar(const BarOptions& options) {
  if (options.days < 1) throw sim::config::ConfigError("--days: must be at least 1");
  const coordination::rewards::RewardKind reward = reward_from(options.reward);
  const coordination::domains::BarProblem bar(options.capacity, options.days);
  const coordination::ris::RisTable table = coordination::ris::make_bar_ris(bar, reward);
  table.discover_all();
  const auto labels = day_labels(options.days);
  fmt::print("RIS of the bar problem, reward {}, capacity {}, {} days ({} effect evaluations)\n",
             options.reward, options.capacity, options.days, table.evaluations());
  fmt::print("row: agent A's day, column: agent B's day; + = B is in A's RIS\n");
  std::string header = fmt::format("{:<3}", "");
  for (const auto& label : labels) header += fmt::format(" {:>2}", label);
  fmt::print("{}\n", header);
  std::ostringstream csv;
  csv << "day";
  for (const auto& label : labels) csv << "," << label;
  csv << "\n";
  nlohmann::ordered_json json;
  json["problem"] = "bar";
  json["reward"] = options.reward;
  json["capacity"] = options.capacity;
  json["days"] = labels;
  double fraction = 0.0;
  for (std::size_t a = 0; a < options.days; ++a) {
    std::string row = fmt::format("{:<3}", labels[a]);
    csv << labels[a];
    std::vector<bool> matrix_row;
    std::vector<std::string> members;
    for (std::size_t b = 0; b < options.days; ++b) {
      const bool in = table.contains(a, b);
      row += fmt::format(" {:>2}", in ? "+" : "-");
      csv << "," << (in ? "+" : "-");
      matrix_row.push_back(in);
      if (in) members.push_back(labels[b]);
    }
    csv << "\n";
    fmt::print("{}\n", row);
    json["matrix"].push_back(matrix_row);
    json["ris"][labels[a]] = members;
    fraction += table.of(a).fraction() / static_cast<double>(options.days);
  }
  json["information_fraction"] = fraction;
  fmt::print("mean information fraction |RIS| / |L|: {:.3f}\n", fraction);
  if (!options.out_dir.empty()) {
    const std::filesystem::path out(options.out_dir);
    sim::config::write_file_atomically(out / "bar_ris.csv", csv.str());
    sim::config::write_file_atomically(out / "bar_ris.json", json.dump(2) + "\n");
    fmt::print("wrote {} and {}\n", (out / "bar_ris.csv").string(),
               (out / "bar_ris.json").string());
  }
  return kExitOk;
}

// ---- icosa ris multirobot --------------------------------------------------------------

struct MultirobotOptions {
  std::vector<std::string> layouts;
  std::size_t pois = 20;
  double size = 60.0;
  double beta = 8.0;
  double cell = 1.0;
  std::uint64_t seed = 1;
  std::string reward = "D";
  std::optional<double> agent_x, agent_y;
  std::string out_dir;
  bool no_plot = false;
};
// A number as the RIS files write it (an ostream's default: 6 significant digits).
std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string plot_script(const std::string& layout, const MultirobotOptions& options,
                        coordination::domains::Vec2 agent, double fraction) {
  const std::string stem = "ris_" + layout;
  const std::string range = "[0:" + number_text(options.size) + "]";
  const char* poi = "with points pt 7 ps 1.5 lc rgb";
  coordination::experiments::GnuplotScript gp;
  gp.png_terminal(800, 800)
      .output(stem + ".png")
      .set("datafile separator ','")
      .set_text("title", fmt::format("RIS ({}) of an agent at ({:.1f}, {:.1f}), layout {}: {:.1f} "
                                     "% of the field",
                                     options.reward, agent.x, agent.y, layout, 100.0 * fraction))
      .set("size square")
      .set("xrange " + range)
      .set("yrange " + range)
      .set("key outside bottom center horizontal")
      .command("half = " + number_text(options.cell / 2.0))
      .plot({coordination::experiments::PlotSeries::file(
                 stem + "_cells.csv",
                 "skip 1 using 1:2:($1-half):($1+half):($2-half):($2+half) with "
                 "boxxyerror fillstyle solid 0.35 noborder linecolor rgb '#9b59b6'")
                 .titled("RIS"),
             coordination::experiments::PlotSeries::file(
                 stem + "_pois.csv",
                 std::string("skip 1 using 2:($5==1 ? $3 : 1/0) ") + poi + " 'black'")
                 .titled("POI in the RIS"),
             coordination::experiments::PlotSeries::file(
                 stem + "_pois.csv",
                 std::string("skip 1 using 2:($5==0 ? $3 : 1/0) ") + poi + " 'red'")
                 .titled("POI outside the RIS"),
             coordination::experiments::PlotSeries::rows(
                 {number_text(agent.x) + "," + number_text(agent.y)},
                 "using 1:2 with points pt 2 ps 3 lw 3 lc rgb 'blue'")
                 .titled("agent")});
  return gp.text();
}

coordination::domains::PoiLayout layout_from(const std::string& name) {
  try {
    return coordination::domains::poi_layout_from_string(name);
  } catch (const std::invalid_argument& error) {
    throw sim::config::ConfigError(std::string("--layout: ") + error.what());
  }
}

// gnuplot, unless --no-plot (then nothing); a ConfigError when it is needed and missing.
std::optional<std::filesystem::path> plotter(const MultirobotOptions& options) {
  if (options.no_plot) return std::nullopt;
  auto gnuplot = coordination::experiments::find_gnuplot();
  if (!gnuplot) {
    throw sim::config::ConfigError(
        "gnuplot not found on PATH: install gnuplot-nox, or pass --no-plot");
  }
  return gnuplot;
}

coordination::domains::Vec2 agent_of(const MultirobotOptions& options) {
  const coordination::domains::Vec2 agent{options.agent_x.value_or(options.size / 2.0),
                                          options.agent_y.value_or(options.size / 2.0)};
  if (agent.x < 0 || agent.x > options.size || agent.y < 0 || agent.y > options.size) {
    throw sim::config::ConfigError("--agent-x/--agent-y: the agent must stand inside the field");
  }
  return agent;
}

// One layout's field, grid and the agent's RIS in it: what its files show.
struct LayoutRis {
  const std::string& name;
  const coordination::domains::PoiField& field;
  const coordination::domains::CellGrid& grid;
  const coordination::ris::RisTable& table;
  std::size_t agent_cell;
  const coordination::rewards::InformationMask& ris;
};

nlohmann::ordered_json layout_json(const LayoutRis& l, const MultirobotOptions& options,
                                   coordination::domains::Vec2 agent) {
  nlohmann::ordered_json json;
  json["layout"] = l.name;
  json["reward"] = options.reward;
  json["seed"] = options.seed;
  json["size"] = options.size;
  json["beta"] = options.beta;
  json["cell_size"] = options.cell;
  json["agent"] = {{"x", agent.x}, {"y", agent.y}, {"cell", l.agent_cell}};
  json["locations"] = l.grid.size();
  json["ris_cells"] = l.ris.visible_count();
  json["information_fraction"] = l.ris.fraction();
  json["effect_evaluations"] = l.table.evaluations();
  return json;
}

// ris_<layout>_pois.csv (every POI, and whether its cell is in the RIS), the same into `json`;
// returns how many are inside.
std::size_t add_pois(const LayoutRis& l, nlohmann::ordered_json& json, std::string& csv) {
  csv = "poi,x,y,value,in_ris\n";
  std::size_t inside = 0;
  for (std::size_t p = 0; p < l.field.pois().size(); ++p) {
    const coordination::domains::Poi& poi = l.field.pois()[p];
    const bool in = l.ris.visible(l.grid.cell_of(poi.position));
    inside += in ? 1 : 0;
    csv += fmt::format("{},{:.6f},{:.6f},{},{}\n", p, poi.position.x, poi.position.y, poi.value,
                       in ? 1 : 0);
    json["pois"].push_back(
        {{"x", poi.position.x}, {"y", poi.position.y}, {"value", poi.value}, {"in_ris", in}});
  }
  return inside;
}

// ris_<layout>_cells.csv: the centre of every cell in the RIS; the same into `json`.
std::string add_cells(const LayoutRis& l, nlohmann::ordered_json& json) {
  std::string csv = "x,y\n";
  for (const std::size_t cell : l.ris.visible_locations()) {
    const coordination::domains::Vec2 c = l.grid.centre(cell);
    csv += fmt::format("{:.6f},{:.6f}\n", c.x, c.y);
    json["ris_centres"].push_back({c.x, c.y});
  }
  return csv;
}

void write_layout(const LayoutRis& l, const MultirobotOptions& options,
                  coordination::domains::Vec2 agent,
                  const std::optional<std::filesystem::path>& gnuplot) {
  const std::filesystem::path out(options.out_dir);
  const std::string stem = "ris_" + l.name;
  nlohmann::ordered_json json = layout_json(l, options, agent);
  std::string pois_csv;
  const std::size_t inside = add_pois(l, json, pois_csv);
  const std::string cells_csv = add_cells(l, json);
  sim::config::write_file_atomically(out / (stem + ".json"), json.dump(2) + "\n");
  sim::config::write_file_atomically(out / (stem + "_pois.csv"), pois_csv);
  sim::config::write_file_atomically(out / (stem + "_cells.csv"), cells_csv);
  fmt::print("{:<13} RIS {:>5} of {} cells ({:5.1f} %), {} of {} POIs inside\n", l.name,
             l.ris.visible_count(), l.grid.size(), 100.0 * l.ris.fraction(), inside,
             l.field.pois().size());
  if (!gnuplot) return;
  const coordination::experiments::PlotFiles files{out / (stem + "_cells.csv"),
                                                   out / (stem + ".gp"), out / (stem + ".png")};
  sim::config::write_file_atomically(files.script,
                                     plot_script(l.name, options, agent, l.ris.fraction()));
  const std::string problem = coordination::experiments::run_gnuplot(*gnuplot, files);
  if (!problem.empty())
    throw std::runtime_error("gnuplot failed on " + files.script.string() + ": " + problem);
}

int run_multirobot(MultirobotOptions options) {
  if (options.out_dir.empty()) throw sim::config::ConfigError("--out: needs an output folder");
  const coordination::rewards::RewardKind reward = reward_from(options.reward);
  if (options.layouts.empty())
    options.layouts = {"corners", "one_corner", "uniform", "concentrated"};
  const auto gnuplot = plotter(options);
  const coordination::domains::Vec2 agent = agent_of(options);
  for (const std::string& name : options.layouts) {
    const coordination::domains::PoiLayout layout = layout_from(name);
    const coordination::domains::PoiField field(
        coordination::domains::make_poi_layout(layout, options.pois, options.size, options.size,
                                               options.seed),
        options.beta);
    const coordination::domains::CellGrid grid(options.size, options.size, options.cell);
    const coordination::ris::RisTable table =
        coordination::ris::make_poi_ris(field, grid, {reward, 1});
    const std::size_t agent_cell = grid.cell_of(agent);
    write_layout({name, field, grid, table, agent_cell, table.of(agent_cell)}, options, agent,
                 gnuplot);
  }
  fmt::print("wrote {}\n", options.out_dir);
  return kExitOk;
}

}  // namespace

void add_ris_command(CLI::App& app) {
  CLI::App* ris = app.add_subcommand(
      "ris", "Discover Reward Interaction Spaces (Algorithm 4): Table 6.1, Figure 6.4");

  auto [bar_command, bar] = add_command<BarOptions>(
      *ris, "bar", "The RIS of every day of the bar problem (Table 6.1)", run_bar);
  add_positive_option(*bar_command, "--days", bar->days, "days in a week");
  add_positive_option(*bar_command, "--capacity", bar->capacity,
                      "bar capacity c in f(x) = x e^(-x/c)");
  bar_command->add_option("--reward", bar->reward, "reward whose RIS is found: D, G or L")
      ->capture_default_str();
  bar_command->add_option("--out", bar->out_dir, "also write bar_ris.csv and bar_ris.json here");

  auto [multi_command, multi] = add_command<MultirobotOptions>(
      *ris, "multirobot",
      "The RIS of an agent in the POI field for given layouts: JSON, CSV and a PNG (Fig. 6.4)",
      run_multirobot);
  multi_command->add_option("--layout", multi->layouts,
                            "corners, one_corner, uniform or concentrated (repeatable; default: "
                            "all four)");
  add_positive_option(*multi_command, "--pois", multi->pois, "POI count");
  add_positive_option(*multi_command, "--size", multi->size, "field side W (the field is W x W)");
  add_positive_option(*multi_command, "--beta", multi->beta, "observation distance beta (eq. 6.1)");
  add_positive_option(*multi_command, "--cell", multi->cell, "location cell size");
  multi_command->add_option("--seed", multi->seed, "layout seed")->capture_default_str();
  multi_command->add_option("--reward", multi->reward, "reward whose RIS is found: D, G or L")
      ->capture_default_str();
  multi_command->add_option("--agent-x", multi->agent_x, "agent x (default: the centre)");
  multi_command->add_option("--agent-y", multi->agent_y, "agent y (default: the centre)");
  multi_command->add_option("--out", multi->out_dir, "output folder (required)");
  multi_command->add_flag("--no-plot", multi->no_plot, "write JSON and CSV only, no gnuplot PNG");
}

}  // namespace icosa::apps::cli
