#include "components/mission/mission_picture.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "coordination/experiments/gnuplot_plot.hpp"
#include "sim/config/atomic_file.hpp"

namespace icosa::components::mission {
namespace {

using coordination::domains::Vec2;

// gnuplot's index of each data block, in the order they are written.
enum Block { kPois = 0, kPaths = 1, kTracks = 2, kStarts = 3 };

std::vector<Vec2> outline(const sim::world::Obstacle& o) {
  std::vector<Vec2> corners;
  if (o.shape == sim::world::Obstacle::Shape::cylinder) {
    for (int k = 0; k <= 48; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 48;
      corners.push_back({o.x_m + o.radius_m * std::cos(a), o.y_m + o.radius_m * std::sin(a)});
    }
    return corners;
  }
  const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
  const double hx = 0.5 * o.size_x_m, hy = 0.5 * o.size_y_m;
  for (const auto& [lx, ly] : {std::pair{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}}) {
    corners.push_back({o.x_m + c * lx - s * ly, o.y_m + s * lx + c * ly});
  }
  return corners;
}

// The data blocks, in Block order.
std::string mission_data(const MissionDrawing& d) {
  std::string data = "# x y [robot]: POIs, planned paths, driven tracks, starts\n";
  for (const auto& poi : d.pois) data += fmt::format("{} {}\n", poi.position.x, poi.position.y);
  data += "\n\n";
  for (const auto& [id, plans] : d.paths) {
    for (const auto& plan : plans) {
      for (const Vec2& w : plan) data += fmt::format("{} {} {}\n", w.x, w.y, id);
      data += "\n";
    }
  }
  data += "0 0 0\n\n\n";  // never empty: gnuplot rejects an empty block
  for (const auto& [id, track] : d.tracks) {
    for (const Vec2& p : track) data += fmt::format("{} {} {}\n", p.x, p.y, id);
    data += "\n";
  }
  data += "\n\n";
  for (const auto& [id, track] : d.tracks) {
    if (!track.empty()) data += fmt::format("{} {} {}\n", track.front().x, track.front().y, id);
  }
  return data;
}

// Obstacles as filled polygons and POIs' observation circles, numbered from 1.
void add_mission_objects(coordination::experiments::GnuplotScript& gp, const MissionDrawing& d) {
  int object = 1;
  for (const sim::world::Obstacle& o : d.obstacles) {
    const auto corners = outline(o);
    std::string polygon =
        fmt::format("object {} polygon from {},{}", object++, corners[0].x, corners[0].y);
    for (std::size_t k = 1; k < corners.size(); ++k) {
      polygon += fmt::format(" to {},{}", corners[k].x, corners[k].y);
    }
    gp.set(polygon + " fs solid 0.6 fc rgb '#555555' lw 0 back");
  }
  for (const auto& poi : d.pois) {
    gp.set(fmt::format(
        "object {} circle at {},{} size {} fs transparent solid 0.12 fc rgb '#2ca02c' lw 0 back",
        object++, poi.position.x, poi.position.y, d.observation_radius_m));
  }
}

// Data block `block` of the mission's data file, drawn as `how`.
std::string block_drawn(Block block, const char* how) {
  return fmt::format("index {} {}", static_cast<int>(block), how);
}

std::string mission_script(const std::filesystem::path& png, const MissionDrawing& d,
                           const std::string& title) {
  using coordination::experiments::PlotSeries;
  const std::string stem = png.stem().string();
  const double width = d.bounds.max_x - d.bounds.min_x, height = d.bounds.max_y - d.bounds.min_y;
  const int pixels_x = 900, pixels_y = std::max(300, static_cast<int>(900 * height / width));
  coordination::experiments::GnuplotScript gp;
  gp.comment(
        fmt::format("Top-down picture of a mission; run `gnuplot {}.gp` here to redraw it.", stem))
      .png_terminal(pixels_x + 200, pixels_y, "sans,10")
      .output(png.filename().string())
      .set_text("title", title)
      .set("size ratio -1")
      .set(fmt::format("xrange [{}:{}]", d.bounds.min_x, d.bounds.max_x))
      .set(fmt::format("yrange [{}:{}]", d.bounds.min_y, d.bounds.max_y))
      .set_text("xlabel", "x [m]")
      .set_text("ylabel", "y [m]")
      .set("key outside right top");
  add_mission_objects(gp, d);
  gp.plot(
      {PlotSeries::file(stem + ".dat", block_drawn(kPois,
                                                   "with points pt 7 ps 1.6 lc rgb "
                                                   "'#2ca02c'"))
           .titled("POI"),
       PlotSeries::same_file(block_drawn(kPaths, "using 1:2:3 with lines dt 2 lw 1.2 lc variable"))
           .titled("planned paths"),
       PlotSeries::same_file(block_drawn(kTracks, "using 1:2:3 with lines lw 2 lc variable"))
           .titled("driven tracks"),
       PlotSeries::same_file(
           block_drawn(kStarts, "using 1:2:3 with points pt 5 ps 1.2 lc variable"))
           .titled("starts")});
  return gp.text();
}

}  // namespace

std::string draw_mission(const std::filesystem::path& png, const MissionDrawing& d,
                         const std::string& title) {
  const std::filesystem::path dir = png.parent_path();
  const std::string stem = png.stem().string();
  const coordination::experiments::PlotFiles files{dir / (stem + ".dat"), dir / (stem + ".gp"),
                                                   png};
  sim::config::write_file_atomically(files.data, mission_data(d));
  sim::config::write_file_atomically(files.script, mission_script(png, d, title));
  const auto gnuplot = coordination::experiments::find_gnuplot();
  if (!gnuplot) return "gnuplot is not installed";
  return coordination::experiments::run_gnuplot(*gnuplot, files);
}

}  // namespace icosa::components::mission
