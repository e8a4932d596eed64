#include "sim/world/terrain.hpp"

#include <cmath>

namespace icosa::sim {

InclineTerrain::InclineTerrain(double angle_rad)
    : slope_(std::tan(angle_rad)), normal_{-std::sin(angle_rad), 0.0, std::cos(angle_rad)} {}

double InclineTerrain::height(double x, double) const { return slope_ * x; }

Vec3 InclineTerrain::normal(double, double) const { return normal_; }

}  // namespace icosa::sim
