#include "sim/world/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace icosa::sim::world {
namespace {

// The unit normal of the surface z = h(x, y) with slope (hx, hy).
geometry::Vec3 normal_from_slope(double hx, double hy) {
  const double inv = 1.0 / std::sqrt(1.0 + hx * hx + hy * hy);
  return {-hx * inv, -hy * inv, inv};
}

// A uniform number in [0, 1) from the generator's raw bits: the std::
// distributions differ between standard libraries, and the same seed must
// give the same terrain everywhere.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// The sphere of `radius` at `p` against an obstacle's solid that reaches down
// from `top` over a footprint. `outside` is p's horizontal offset from the
// footprint's nearest point (zero inside); inside the footprint `wall_gap` is
// p's distance to the nearest side and `wall_dir` the unit horizontal
// direction out of it.
SurfaceContact solid_contact(const geometry::Vec3& p, double radius, double top, double out_x,
                             double out_y, bool inside, double wall_gap, double wall_x,
                             double wall_y) {
  SurfaceContact c;
  c.obstacle = true;
  if (!inside || p.z >= top) {
    // Apart from the solid: the clearance to its nearest point (top face,
    // side wall or edge).
    const double dz = std::max(0.0, p.z - top);
    const double gap = std::sqrt(out_x * out_x + out_y * out_y + dz * dz);
    if (gap > 1e-12) c.normal = {out_x / gap, out_y / gap, dz / gap};
    c.depth = radius - gap;
    return c;
  }
  // Inside the solid: pushed out through the nearer of the top and the walls.
  const double below_top = top - p.z;
  if (wall_gap < below_top) {
    c.normal = {wall_x, wall_y, 0.0};
    c.depth = radius + wall_gap;
  } else {
    c.depth = radius + below_top;
  }
  return c;
}

}  // namespace

SurfaceContact Terrain::contact(const geometry::Vec3& p, double radius) const {
  SurfaceContact c;
  c.normal = normal(p.x, p.y);
  c.depth = radius - (p.z - height(p.x, p.y)) * c.normal.z;
  return c;
}

InclineTerrain::InclineTerrain(double angle_rad)
    : slope_(std::tan(angle_rad)), normal_{-std::sin(angle_rad), 0.0, std::cos(angle_rad)} {}

double InclineTerrain::height(double x, double) const { return slope_ * x; }

geometry::Vec3 InclineTerrain::normal(double, double) const { return normal_; }

// ---------------------------------------------------------------- hills

HillsTerrain::HillsTerrain(const HillsSpec& spec) : spec_(spec) {
  if (!(spec.max_grade_rad >= 0.0 && spec.max_grade_rad < 0.5 * M_PI)) {
    throw std::invalid_argument("hills: max grade must lie in [0, 90) degrees");
  }
  const double extent = spec.extent_m, mean_radius = spec.hill_radius_m;
  if (!(mean_radius > 0.0) || !(extent >= 2.5 * mean_radius) || !(extent <= 100.0 * mean_radius)) {
    throw std::invalid_argument(
        "hills: need hill radius > 0 and 2.5 <= extent / hill radius <= 100");
  }
  draw_bumps();
  index_bumps();
  // Scale to the requested grade.
  const double best = steepest_slope_sq();
  const double scale = best > 0.0 ? std::tan(spec.max_grade_rad) / std::sqrt(best) : 0.0;
  for (Bump& bump : bumps_) bump.amplitude *= scale;
}

void HillsTerrain::draw_bumps() {
  // Bumps cover the hilly square about twice over: rolling ground with few
  // flat gaps. Each lies wholly inside the square, so outside it z = 0.
  constexpr double kCoverage = 2.0;
  const double extent = spec_.extent_m, mean_radius = spec_.hill_radius_m;
  const double inner = extent - 2.0 * mean_radius;
  const auto count = static_cast<std::size_t>(
      std::max(1.0, std::round(kCoverage * inner * inner / (M_PI * mean_radius * mean_radius))));
  std::mt19937_64 rng(spec_.seed);
  bumps_.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double radius = mean_radius * (0.75 + 0.5 * uniform01(rng));
    const double span = extent - 2.0 * radius;
    const double x = -0.5 * extent + radius + span * uniform01(rng);
    const double y = -0.5 * extent + radius + span * uniform01(rng);
    const double size = 0.25 + 0.75 * uniform01(rng);
    const double sign = uniform01(rng) < 0.5 ? -1.0 : 1.0;
    bumps_.push_back({x, y, radius * radius, sign * size});
  }
}

void HillsTerrain::index_bumps() {
  // Cells of half a hill radius: a lookup then visits a handful of bumps.
  const double extent = spec_.extent_m;
  cell_m_ = 0.5 * spec_.hill_radius_m;
  cells_per_side_ = static_cast<int>(std::ceil(extent / cell_m_));
  cells_.assign(static_cast<std::size_t>(cells_per_side_) * cells_per_side_, {});
  auto index = [&](double v) {
    return std::clamp(static_cast<int>(std::floor((v + 0.5 * extent) / cell_m_)), 0,
                      cells_per_side_ - 1);
  };
  for (std::size_t b = 0; b < bumps_.size(); ++b) {
    const Bump& bump = bumps_[b];
    const double r = std::sqrt(bump.radius_sq);
    for (int j = index(bump.y - r); j <= index(bump.y + r); ++j) {
      for (int i = index(bump.x - r); i <= index(bump.x + r); ++i) {
        // Keep the bump only where its disc meets the cell.
        const double x0 = -0.5 * extent + i * cell_m_, y0 = -0.5 * extent + j * cell_m_;
        const double dx = bump.x - std::clamp(bump.x, x0, x0 + cell_m_);
        const double dy = bump.y - std::clamp(bump.y, y0, y0 + cell_m_);
        if (dx * dx + dy * dy < bump.radius_sq) {
          cells_[static_cast<std::size_t>(j) * cells_per_side_ + i].push_back(
              static_cast<std::uint32_t>(b));
        }
      }
    }
  }
}

double HillsTerrain::slope_sq(double x, double y) const {
  double h = 0.0, hx = 0.0, hy = 0.0;
  evaluate(x, y, h, hx, hy);
  return hx * hx + hy * hy;
}

// |grad h|^2 is sampled on a grid much finer than a hill, and each grid peak
// near the largest is climbed to the exact local maximum.
double HillsTerrain::steepest_slope_sq() const {
  const double extent = spec_.extent_m;
  const double spacing = 0.75 * spec_.hill_radius_m / 16.0;
  const int n = static_cast<int>(std::ceil(extent / spacing)) + 1;
  const double step = extent / (n - 1);
  std::vector<float> grid(static_cast<std::size_t>(n) * n);
  double grid_best = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double value = slope_sq(-0.5 * extent + i * step, -0.5 * extent + j * step);
      grid[static_cast<std::size_t>(j) * n + i] = static_cast<float>(value);
      grid_best = std::max(grid_best, value);
    }
  }
  auto at = [&](int i, int j) { return grid[static_cast<std::size_t>(j) * n + i]; };
  double best = grid_best;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float value = at(i, j);
      // The grid misses a peak by well under 10% of the slope: climb only
      // those that could beat the best.
      if (value < 0.8 * grid_best) continue;
      bool peak = true;
      for (int dj = -1; dj <= 1 && peak; ++dj) {
        for (int di = -1; di <= 1 && peak; ++di) {
          const int ii = i + di, jj = j + dj;
          if (ii < 0 || jj < 0 || ii >= n || jj >= n) continue;
          peak = at(ii, jj) <= value;
        }
      }
      if (peak)
        best = std::max(best, climb(-0.5 * extent + i * step, -0.5 * extent + j * step, step));
    }
  }
  return best;
}

// Compass search from (x, y), starting with moves of `move`: the local
// maximum of |grad h|^2.
double HillsTerrain::climb(double x, double y, double move) const {
  double here = slope_sq(x, y);
  for (int iteration = 0; iteration < 10000 && move > 1e-9 * spec_.hill_radius_m; ++iteration) {
    double next_x = x, next_y = y, next = here;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const double v = slope_sq(x + di * move, y + dj * move);
        if (v > next) next = v, next_x = x + di * move, next_y = y + dj * move;
      }
    }
    if (next > here) {
      x = next_x, y = next_y, here = next;
    } else {
      move *= 0.5;
    }
  }
  return here;
}

const std::vector<std::uint32_t>* HillsTerrain::cell_at(double x, double y) const {
  const double half = 0.5 * spec_.extent_m;
  if (!(std::abs(x) <= half && std::abs(y) <= half)) return nullptr;
  const int i = std::min(static_cast<int>((x + half) / cell_m_), cells_per_side_ - 1);
  const int j = std::min(static_cast<int>((y + half) / cell_m_), cells_per_side_ - 1);
  return &cells_[static_cast<std::size_t>(j) * cells_per_side_ + i];
}

void HillsTerrain::evaluate(double x, double y, double& h, double& hx, double& hy) const {
  h = hx = hy = 0.0;
  const std::vector<std::uint32_t>* cell = cell_at(x, y);
  if (cell == nullptr) return;
  for (const std::uint32_t b : *cell) {
    const Bump& bump = bumps_[b];
    const double dx = x - bump.x, dy = y - bump.y;
    const double d2 = dx * dx + dy * dy;
    if (d2 >= bump.radius_sq) continue;
    // a u^3 with u = 1 - d^2/R^2; its gradient is -6 a u^2 (dx, dy) / R^2.
    const double u = 1.0 - d2 / bump.radius_sq;
    h += bump.amplitude * u * u * u;
    const double g = -6.0 * bump.amplitude * u * u / bump.radius_sq;
    hx += g * dx;
    hy += g * dy;
  }
}

double HillsTerrain::height(double x, double y) const {
  double h, hx, hy;
  evaluate(x, y, h, hx, hy);
  return h;
}

geometry::Vec3 HillsTerrain::normal(double x, double y) const {
  double h, hx, hy;
  evaluate(x, y, h, hx, hy);
  return normal_from_slope(hx, hy);
}

double HillsTerrain::max_slope() const { return std::tan(spec_.max_grade_rad); }

// ---------------------------------------------------------------- obstacles

Obstacle Obstacle::box(double x, double y, double size_x, double size_y, double height,
                       double yaw_rad) {
  return Obstacle{.shape = Shape::box,
                  .x_m = x,
                  .y_m = y,
                  .size_x_m = size_x,
                  .size_y_m = size_y,
                  .yaw_rad = yaw_rad,
                  .height_m = height};
}

Obstacle Obstacle::cylinder(double x, double y, double radius, double height) {
  return Obstacle{
      .shape = Shape::cylinder, .x_m = x, .y_m = y, .radius_m = radius, .height_m = height};
}

CompositeTerrain::CompositeTerrain(std::shared_ptr<const Terrain> base,
                                   std::vector<Obstacle> obstacles)
    : base_(std::move(base)), obstacles_(std::move(obstacles)) {
  if (!base_) throw std::invalid_argument("composite terrain: no base terrain");
  placed_.reserve(obstacles_.size());
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    const bool box = o.shape == Obstacle::Shape::box;
    const bool valid = o.height_m > 0.0 && std::isfinite(o.height_m) &&
                       (box ? o.size_x_m > 0.0 && o.size_y_m > 0.0 : o.radius_m > 0.0);
    if (!valid) {
      throw std::invalid_argument("obstacle " + std::to_string(i) +
                                  ": sizes, radius and height must be positive");
    }
    Placed p{};
    p.cos_yaw = std::cos(o.yaw_rad);
    p.sin_yaw = std::sin(o.yaw_rad);
    p.half_x = 0.5 * o.size_x_m;
    p.half_y = 0.5 * o.size_y_m;
    p.radius_sq = o.radius_m * o.radius_m;
    p.reach = box ? std::hypot(p.half_x, p.half_y) : o.radius_m;
    p.top = base_->height(o.x_m, o.y_m) + o.height_m;
    placed_.push_back(p);
  }
}

double CompositeTerrain::highest_top(double x, double y) const {
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    const Placed& p = placed_[i];
    const double dx = x - o.x_m, dy = y - o.y_m;
    if (dx * dx + dy * dy > p.reach * p.reach || p.top <= best) continue;
    bool inside;
    if (o.shape == Obstacle::Shape::box) {
      const double u = p.cos_yaw * dx + p.sin_yaw * dy;  // in the box's frame
      const double v = -p.sin_yaw * dx + p.cos_yaw * dy;
      inside = std::abs(u) <= p.half_x && std::abs(v) <= p.half_y;
    } else {
      inside = dx * dx + dy * dy <= p.radius_sq;
    }
    if (inside) best = p.top;
  }
  return best;
}

double CompositeTerrain::height(double x, double y) const {
  return std::max(base_->height(x, y), highest_top(x, y));
}

geometry::Vec3 CompositeTerrain::normal(double x, double y) const {
  if (highest_top(x, y) >= base_->height(x, y)) return {0.0, 0.0, 1.0};
  return base_->normal(x, y);
}

SurfaceContact CompositeTerrain::obstacle_contact(std::size_t i, const geometry::Vec3& p,
                                                  double radius) const {
  const Obstacle& o = obstacles_[i];
  const Placed& s = placed_[i];
  const double dx = p.x - o.x_m, dy = p.y - o.y_m;
  if (o.shape == Obstacle::Shape::box) {
    const double u = s.cos_yaw * dx + s.sin_yaw * dy;
    const double v = -s.sin_yaw * dx + s.cos_yaw * dy;
    const double out_u = u - std::clamp(u, -s.half_x, s.half_x);
    const double out_v = v - std::clamp(v, -s.half_y, s.half_y);
    const bool inside = out_u == 0.0 && out_v == 0.0;
    // The nearer wall from inside, in the box's frame.
    const double gap_u = s.half_x - std::abs(u), gap_v = s.half_y - std::abs(v);
    const double wall_u = gap_u <= gap_v ? (u < 0.0 ? -1.0 : 1.0) : 0.0;
    const double wall_v = gap_u <= gap_v ? 0.0 : (v < 0.0 ? -1.0 : 1.0);
    // Back to the world frame.
    return solid_contact(p, radius, s.top, s.cos_yaw * out_u - s.sin_yaw * out_v,
                         s.sin_yaw * out_u + s.cos_yaw * out_v, inside, std::min(gap_u, gap_v),
                         s.cos_yaw * wall_u - s.sin_yaw * wall_v,
                         s.sin_yaw * wall_u + s.cos_yaw * wall_v);
  }
  const double d = std::hypot(dx, dy);
  const bool inside = d <= o.radius_m;
  const double ux = d > 1e-12 ? dx / d : 1.0, uy = d > 1e-12 ? dy / d : 0.0;
  const double out = std::max(0.0, d - o.radius_m);
  return solid_contact(p, radius, s.top, out * ux, out * uy, inside, o.radius_m - d, ux, uy);
}

SurfaceContact CompositeTerrain::contact(const geometry::Vec3& p, double radius) const {
  SurfaceContact best = base_->contact(p, radius);
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const double dx = p.x - obstacles_[i].x_m, dy = p.y - obstacles_[i].y_m;
    const double reach = placed_[i].reach + radius;
    if (dx * dx + dy * dy > reach * reach) continue;
    const SurfaceContact c = obstacle_contact(i, p, radius);
    if (c.depth > best.depth) best = c;
  }
  return best;
}

}  // namespace icosa::sim::world
