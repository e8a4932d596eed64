#include "coordination/domains/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace icosa::coordination::domains {
namespace {

std::size_t count_cells(double extent, double size) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(extent / size - 1e-9)));
}

std::size_t clamp_index(double coordinate, double size, std::size_t count) {
  if (!(coordinate > 0.0)) return 0;
  const auto index = static_cast<std::size_t>(coordinate / size);
  return std::min(index, count - 1);
}

}  // namespace

CellGrid::CellGrid(double width, double height, double cell_size)
    : width_(width), height_(height), cell_size_(cell_size) {
  if (!(width > 0.0) || !(height > 0.0) || !(cell_size > 0.0)) {
    throw std::invalid_argument("CellGrid: width, height and cell size must be positive");
  }
  columns_ = count_cells(width, cell_size);
  rows_ = count_cells(height, cell_size);
}

std::size_t CellGrid::cell_of(Vec2 point) const {
  return clamp_index(point.y, cell_size_, rows_) * columns_ +
         clamp_index(point.x, cell_size_, columns_);
}

Vec2 CellGrid::min_corner(std::size_t cell) const {
  return {static_cast<double>(cell % columns_) * cell_size_,
          static_cast<double>(cell / columns_) * cell_size_};
}

Vec2 CellGrid::max_corner(std::size_t cell) const {
  const Vec2 low = min_corner(cell);
  return {std::min(width_, low.x + cell_size_), std::min(height_, low.y + cell_size_)};
}

Vec2 CellGrid::centre(std::size_t cell) const {
  return (min_corner(cell) + max_corner(cell)) * 0.5;
}

}  // namespace icosa::coordination::domains
