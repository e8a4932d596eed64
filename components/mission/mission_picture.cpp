#include "components/mission/mission_picture.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "coordination/experiments/gnuplot_plot.hpp"
#include "sim/config/atomic_file.hpp"

namespace icosa::components {
namespace {

using coordination::Vec2;

// gnuplot's index of each data block, in the order they are written.
enum Block { kPois = 0, kPaths = 1, kTracks = 2, kStarts = 3 };

std::vector<Vec2> outline(const sim::Obstacle& o) {
  std::vector<Vec2> corners;
  if (o.shape == sim::Obstacle::Shape::cylinder) {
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
std::string mission_objects(const MissionDrawing& d) {
  std::string script;
  int object = 1;
  for (const sim::Obstacle& o : d.obstacles) {
    const auto corners = outline(o);
    script += fmt::format("set object {} polygon from {},{}", object++, corners[0].x, corners[0].y);
    for (std::size_t k = 1; k < corners.size(); ++k) {
      script += fmt::format(" to {},{}", corners[k].x, corners[k].y);
    }
    script += " fs solid 0.6 fc rgb '#555555' lw 0 back\n";
  }
  for (const auto& poi : d.pois) {
    script += fmt::format(
        "set object {} circle at {},{} size {} fs transparent solid 0.12 fc rgb '#2ca02c' lw 0 "
        "back\n",
        object++, poi.position.x, poi.position.y, d.observation_radius_m);
  }
  return script;
}

std::string mission_script(const std::filesystem::path& png, const MissionDrawing& d,
                           const std::string& title) {
  const std::string stem = png.stem().string();
  const double width = d.bounds.max_x - d.bounds.min_x, height = d.bounds.max_y - d.bounds.min_y;
  const int pixels_x = 900, pixels_y = std::max(300, static_cast<int>(900 * height / width));
  std::string script = fmt::format(
      "# Top-down picture of a mission; run `gnuplot {}.gp` here to redraw it.\n"
      "set terminal pngcairo size {},{} font 'sans,10'\n"
      "set output {}\n"
      "set title {}\n"
      "set size ratio -1\n"
      "set xrange [{}:{}]\nset yrange [{}:{}]\n"
      "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset key outside right top\n",
      stem, pixels_x + 200, pixels_y, coordination::gnuplot_string(png.filename().string()),
      coordination::gnuplot_string(title), d.bounds.min_x, d.bounds.max_x, d.bounds.min_y,
      d.bounds.max_y);
  script += mission_objects(d);
  script += fmt::format(
      "plot {0} index {1} with points pt 7 ps 1.6 lc rgb '#2ca02c' title 'POI', \\\n"
      "     '' index {2} using 1:2:3 with lines dt 2 lw 1.2 lc variable title 'planned paths', \\\n"
      "     '' index {3} using 1:2:3 with lines lw 2 lc variable title 'driven tracks', \\\n"
      "     '' index {4} using 1:2:3 with points pt 5 ps 1.2 lc variable title 'starts'\n",
      coordination::gnuplot_string(stem + ".dat"), static_cast<int>(kPois),
      static_cast<int>(kPaths), static_cast<int>(kTracks), static_cast<int>(kStarts));
  return script;
}

}  // namespace

std::string draw_mission(const std::filesystem::path& png, const MissionDrawing& d,
                         const std::string& title) {
  const std::filesystem::path dir = png.parent_path();
  const std::string stem = png.stem().string();
  const coordination::PlotFiles files{dir / (stem + ".dat"), dir / (stem + ".gp"), png};
  config::write_file_atomically(files.data, mission_data(d));
  config::write_file_atomically(files.script, mission_script(png, d, title));
  const auto gnuplot = coordination::find_gnuplot();
  if (!gnuplot) return "gnuplot is not installed";
  return coordination::run_gnuplot(*gnuplot, files);
}

}  // namespace icosa::components
