#pragma once

// A uniform grid of square cells over the field [0,width] x [0,height]: the location map
// (eq. 6.2) of the POI domains, and the action set of the abstract multi-robot problem.
// Cells are numbered row by row: cell = row * columns + column. The last row/column may be
// narrower when the size does not divide the field.

#include <cstddef>

#include "coordination/domains/vec2.hpp"

namespace icosa::coordination::domains {

class CellGrid {
 public:
  CellGrid(double width, double height, double cell_size);

  double width() const { return width_; }
  double height() const { return height_; }
  double cell_size() const { return cell_size_; }
  std::size_t columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  std::size_t size() const { return columns_ * rows_; }

  // The cell holding a point; points outside the field go to the nearest cell.
  std::size_t cell_of(Vec2 point) const;
  // Centre of a cell (of its part inside the field).
  Vec2 centre(std::size_t cell) const;
  // Corners of a cell, clipped to the field.
  Vec2 min_corner(std::size_t cell) const;
  Vec2 max_corner(std::size_t cell) const;

 private:
  double width_, height_, cell_size_;
  std::size_t columns_, rows_;
};

}  // namespace icosa::coordination::domains
