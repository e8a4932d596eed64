#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "sim/geometry/icosahedron.hpp"

// Kept C++17-clean: the Simbody files (shard.cpp, robot_forces.cpp) are C++17.
namespace icosa::sim::world {

// Where a sphere touches the ground: the unit normal out of the ground and
// the penetration depth (radius minus clearance; <= 0 when apart).
struct SurfaceContact {
  geometry::Vec3 normal{0.0, 0.0, 1.0};
  double depth = 0.0;
  // The sphere meets an obstacle's solid, not the ground (a controller tells a
  // robot leaning on a box from one standing on flat ground by it).
  bool obstacle = false;
};

// Where a capsule a-b (a rod: its axis swept by its radius) touches the ground
// along its shaft: at the axis point a + s (b - a). Only contacts deeper than
// both ends and more than one radius from them count (the end spheres carry
// the rest); between one and two radii from an end the depth fades in.
struct ShaftContact {
  double s = 0.0;
  SurfaceContact contact;
};

// The ground robots touch: a height field z = height(x, y) with its normal.
class Terrain {
 public:
  virtual ~Terrain() = default;
  virtual double height(double x, double y) const = 0;
  // Unit normal pointing out of the ground.
  virtual geometry::Vec3 normal(double x, double y) const = 0;
  // The contact of a sphere of `radius` centred at `p`. The default is the
  // height-field rule the world applies: clearance (p.z - height) * normal.z.
  // Terrains with real side walls (obstacles) override it, so a world that
  // calls it gets sideways contact forces; one that uses height() and
  // normal() sees obstacles only as steps in height.
  virtual SurfaceContact contact(const geometry::Vec3& p, double radius) const;
  // The deepest shaft contact of the capsule a-b (see ShaftContact), or none.
  // The default searches contact() along the axis: samples every 10 cm, then
  // a golden-section refinement around the deepest (enough for smooth
  // ground, whose sag between samples is well under a millimetre). Planes
  // override it: their depth is linear along a rod, deepest at an end.
  virtual std::optional<ShaftContact> shaft_contact(const geometry::Vec3& a,
                                                    const geometry::Vec3& b, double radius) const;
};

// z = 0.
class FlatTerrain final : public Terrain {
 public:
  double height(double, double) const override { return 0.0; }
  geometry::Vec3 normal(double, double) const override { return {0.0, 0.0, 1.0}; }
  std::optional<ShaftContact> shaft_contact(const geometry::Vec3&, const geometry::Vec3&,
                                            double) const override {
    return std::nullopt;
  }
};

// A plane through the origin rising at `angle_rad` toward +x.
class InclineTerrain final : public Terrain {
 public:
  explicit InclineTerrain(double angle_rad);
  double height(double x, double y) const override;
  geometry::Vec3 normal(double x, double y) const override;
  std::optional<ShaftContact> shaft_contact(const geometry::Vec3&, const geometry::Vec3&,
                                            double) const override {
    return std::nullopt;
  }

 private:
  double slope_;
  geometry::Vec3 normal_;
};

struct HillsSpec {
  // The steepest slope anywhere, as an angle: max |grad h| = tan(max_grade_rad).
  double max_grade_rad = 0.17453292519943295;  // 10 degrees
  std::uint64_t seed = 1;
  // The hills lie inside the square |x|, |y| <= extent_m / 2, centred on the
  // origin; outside it the ground is exactly z = 0.
  double extent_m = 20.0;
  // Mean footprint radius of one hill (each is drawn in 0.75-1.25 times it).
  double hill_radius_m = 3.0;
};

// Smooth random hills and hollows: a sum of compact bumps
// a (1 - r^2/R^2)^3 (C2: height, slope and curvature continuous, zero at
// r = R), with centres, radii and signed heights drawn from the seed, then
// scaled so that the steepest slope is exactly the requested grade (found on
// a fine grid and refined; the scale is fixed at construction). Same spec,
// same terrain: the draws avoid std:: distributions, whose output differs
// between standard libraries. Height and normal are analytic; each
// evaluation touches only the few bumps near (x, y).
class HillsTerrain final : public Terrain {
 public:
  explicit HillsTerrain(const HillsSpec& spec);
  double height(double x, double y) const override;
  geometry::Vec3 normal(double x, double y) const override;

  const HillsSpec& spec() const { return spec_; }
  std::size_t hill_count() const { return bumps_.size(); }
  // tan(max_grade_rad): the largest |grad h|, by construction.
  double max_slope() const;

 private:
  struct Bump {
    double x, y, radius_sq, amplitude;
  };
  // The construction: bumps drawn from the seed, listed per grid cell.
  void draw_bumps();
  void index_bumps();
  // The largest |grad h|^2 of the unscaled bumps, and the local maximum of it
  // a compass search finds from (x, y) with first moves of `move`.
  double steepest_slope_sq() const;
  double climb(double x, double y, double move) const;
  // h and its gradient at (x, y), summed over the bumps near it.
  void evaluate(double x, double y, double& h, double& hx, double& hy) const;
  double slope_sq(double x, double y) const;
  const std::vector<std::uint32_t>* cell_at(double x, double y) const;

  HillsSpec spec_;
  std::vector<Bump> bumps_;
  // A uniform grid over the hilly square; each cell lists the bumps whose
  // footprint overlaps it.
  double cell_m_ = 1.0;
  int cells_per_side_ = 0;
  std::vector<std::vector<std::uint32_t>> cells_;
};

// A static obstacle standing on the ground: a box (footprint size_x by
// size_y, turned by yaw about its vertical axis) or a vertical cylinder. Its
// top is at height_m above the base ground under its centre; its solid
// reaches down into the ground.
struct Obstacle {
  enum class Shape { box, cylinder };
  Shape shape = Shape::box;
  double x_m = 0.0;  // footprint centre
  double y_m = 0.0;
  double size_x_m = 1.0;  // box
  double size_y_m = 1.0;
  double yaw_rad = 0.0;
  double radius_m = 0.5;  // cylinder
  double height_m = 0.5;

  static Obstacle box(double x, double y, double size_x, double size_y, double height,
                      double yaw_rad = 0.0);
  static Obstacle cylinder(double x, double y, double radius, double height);
};

// A base terrain with obstacles on it. As a height field: height is the
// highest of the base and the tops of obstacles whose footprint holds (x, y),
// the normal is (0, 0, 1) on a top and the base's elsewhere, so through
// height()/normal() an obstacle's side is only a step (no sideways force).
// contact() treats each obstacle as a solid prism (top face, side walls,
// rounded edges) and returns the deepest of it and the base.
class CompositeTerrain final : public Terrain {
 public:
  CompositeTerrain(std::shared_ptr<const Terrain> base, std::vector<Obstacle> obstacles);
  double height(double x, double y) const override;
  geometry::Vec3 normal(double x, double y) const override;
  SurfaceContact contact(const geometry::Vec3& p, double radius) const override;
  // The deepest of the base's shaft contact and each obstacle's. The signed
  // distance to an obstacle (a convex prism) is convex along a straight axis,
  // so a golden-section search over the whole rod finds its deepest point
  // exactly: a rod across a box edge rests on the edge.
  std::optional<ShaftContact> shaft_contact(const geometry::Vec3& a, const geometry::Vec3& b,
                                            double radius) const override;

  const Terrain& base() const { return *base_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  // The height of obstacle i's top.
  double top(std::size_t i) const { return placed_[i].top; }

 private:
  struct Placed {
    double cos_yaw, sin_yaw, half_x, half_y, radius_sq, reach, top;
  };
  // The highest obstacle top over (x, y); -infinity when none.
  double highest_top(double x, double y) const;
  // The sphere at p against obstacle i's solid, however far apart.
  SurfaceContact obstacle_contact(std::size_t i, const geometry::Vec3& p, double radius) const;

  std::shared_ptr<const Terrain> base_;
  std::vector<Obstacle> obstacles_;
  std::vector<Placed> placed_;
};

}  // namespace icosa::sim::world
