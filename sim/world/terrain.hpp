#pragma once

#include <memory>

#include "sim/geometry/icosahedron.hpp"

namespace icosa::sim {

// The ground robots touch: a height field z = height(x, y) with its normal.
// Static obstacles (boxes, cylinders) and random hills are not in yet.
class Terrain {
 public:
  virtual ~Terrain() = default;
  virtual double height(double x, double y) const = 0;
  // Unit normal pointing out of the ground.
  virtual Vec3 normal(double x, double y) const = 0;
};

// z = 0.
class FlatTerrain final : public Terrain {
 public:
  double height(double, double) const override { return 0.0; }
  Vec3 normal(double, double) const override { return {0.0, 0.0, 1.0}; }
};

// A plane through the origin rising at `angle_rad` toward +x.
class InclineTerrain final : public Terrain {
 public:
  explicit InclineTerrain(double angle_rad);
  double height(double x, double y) const override;
  Vec3 normal(double x, double y) const override;

 private:
  double slope_;
  Vec3 normal_;
};

}  // namespace icosa::sim
