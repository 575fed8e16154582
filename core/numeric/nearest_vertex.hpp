#pragma once
//! Exact nearest-point queries over a fixed point set: the answer is defined without reference to the
//! search structure (smallest squared_norm(point - query), ties to the smaller index), so any exact
//! search, including brute force, returns the same index.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::numeric {

//! A uniform grid over the points' bounding box with cells about diagonal / sqrt(n) wide (surface
//! samples then fill O(n) cells with O(1) points each), stored as sorted (cell, point) pairs, with where
//! each column of cells (x, y, all z) begins among them: at most about n columns, since a grid of
//! cells diagonal / sqrt(n) wide has at most sqrt(n) + 1 of them per axis.
class NearestVertexGrid {
 public:
  //! Precondition: `points` is not empty and every coordinate is finite. O(n log n).
  explicit NearestVertexGrid(std::vector<Vec3> points);

  //! The index i minimising squared_norm(points[i] - query), the smallest such i on a tie. Visits the
  //! query's cell and then rings of cells around it until no unvisited cell can hold a point as near.
  VertexIndex nearest(const Vec3& query) const;

 private:
  using Cell = std::array<std::int64_t, 3>;
  Cell cell_of(const Vec3& p) const;
  static std::uint64_t key(const Cell& c);

  std::vector<Vec3> points_;
  Vec3 origin_;
  double cell_size_ = 1.0;
  std::int64_t cells_per_axis_ = 1;
  std::vector<std::pair<std::uint64_t, VertexIndex>> sorted_;
  std::vector<std::uint32_t> column_start_;  // column x * cells_per_axis_ + y is sorted_[start[c], start[c + 1])
};

}  // namespace mesh567::numeric
