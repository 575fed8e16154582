#include "core/numeric/nearest_vertex.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mesh567::numeric {

NearestVertexGrid::NearestVertexGrid(std::vector<Vec3> points) : points_(std::move(points)) {
  Vec3 lo = points_.front();
  Vec3 hi = points_.front();
  for (const Vec3& p : points_) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  origin_ = lo;
  const double diagonal = norm(hi - lo);
  const double n = static_cast<double>(points_.size());
  cell_size_ = diagonal > 0.0 ? diagonal / std::sqrt(n) : 1.0;
  // 21 bits per axis keep the packed key in 64 bits; the cap only matters for absurdly thin sets.
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  cell_size_ = std::max(cell_size_, extent / static_cast<double>((1 << 20) - 1));
  cells_per_axis_ = static_cast<std::int64_t>(extent / cell_size_) + 1;
  sorted_.reserve(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    sorted_.emplace_back(key(cell_of(points_[i])), static_cast<VertexIndex>(i));
  }
  std::sort(sorted_.begin(), sorted_.end());
  const auto columns = static_cast<std::size_t>(cells_per_axis_ * cells_per_axis_);
  column_start_.assign(columns + 1, 0);
  const auto per_axis = static_cast<std::uint64_t>(cells_per_axis_);
  for (const auto& entry : sorted_) {
    const std::uint64_t x = entry.first >> 42U;
    const std::uint64_t y = (entry.first >> 21U) & ((std::uint64_t{1} << 21U) - 1U);
    ++column_start_[x * per_axis + y + 1];
  }
  for (std::size_t c = 0; c < columns; ++c) column_start_[c + 1] += column_start_[c];
}

NearestVertexGrid::Cell NearestVertexGrid::cell_of(const Vec3& p) const {
  const auto axis = [&](double coordinate, double start) {
    const double c = std::floor((coordinate - start) / cell_size_);
    return static_cast<std::int64_t>(std::clamp(c, 0.0, static_cast<double>(cells_per_axis_ - 1)));
  };
  return {axis(p.x, origin_.x), axis(p.y, origin_.y), axis(p.z, origin_.z)};
}

std::uint64_t NearestVertexGrid::key(const Cell& c) {
  return (static_cast<std::uint64_t>(c[0]) << 42) | (static_cast<std::uint64_t>(c[1]) << 21) |
         static_cast<std::uint64_t>(c[2]);
}

VertexIndex NearestVertexGrid::nearest(const Vec3& query) const {
  const Cell centre = cell_of(query);
  const std::int64_t last = cells_per_axis_ - 1;
  VertexIndex best = std::numeric_limits<VertexIndex>::max();
  double best_distance2 = std::numeric_limits<double>::infinity();
  // Cells (x, y, z_lo..z_hi) have consecutive keys, so one search finds the whole column run.
  const auto visit_column = [&](std::int64_t x, std::int64_t y, std::int64_t z_lo, std::int64_t z_hi) {
    if (x < 0 || x > last || y < 0 || y > last) return;
    z_lo = std::max<std::int64_t>(z_lo, 0);
    z_hi = std::min(z_hi, last);
    if (z_lo > z_hi) return;
    const std::uint64_t end = key({x, y, z_hi});
    const auto column = static_cast<std::size_t>(x * cells_per_axis_ + y);
    const auto column_end = sorted_.begin() + column_start_[column + 1];
    auto it = std::lower_bound(sorted_.begin() + column_start_[column], column_end,
                               std::pair<std::uint64_t, VertexIndex>{key({x, y, z_lo}), 0});
    for (; it != column_end && it->first <= end; ++it) {
      const double distance2 = squared_norm(points_[it->second] - query);
      if (distance2 < best_distance2 || (distance2 == best_distance2 && it->second < best)) {
        best = it->second;
        best_distance2 = distance2;
      }
    }
  };
  const double coordinates[3] = {query.x, query.y, query.z};
  const double origins[3] = {origin_.x, origin_.y, origin_.z};
  for (std::int64_t ring = 0;; ++ring) {
    for (std::int64_t dx = -ring; dx <= ring; ++dx) {
      for (std::int64_t dy = -ring; dy <= ring; ++dy) {
        const std::int64_t x = centre[0] + dx;
        const std::int64_t y = centre[1] + dy;
        if (std::abs(dx) == ring || std::abs(dy) == ring) {
          visit_column(x, y, centre[2] - ring, centre[2] + ring);
        } else {  // inside the shell only the two z faces belong to this ring
          visit_column(x, y, centre[2] - ring, centre[2] - ring);
          visit_column(x, y, centre[2] + ring, centre[2] + ring);
        }
      }
    }
    // Every unvisited point lies in a cell beyond one of the faces of the visited block of cells that
    // has cells behind it, so it is at least that face's distance from the query; the small margin
    // absorbs rounding in cell_of.
    double reach = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < 3; ++i) {
      if (centre[i] - ring > 0) {
        reach = std::min(reach, coordinates[i] - (origins[i] + static_cast<double>(centre[i] - ring) * cell_size_));
      }
      if (centre[i] + ring < last) {
        reach = std::min(reach, (origins[i] + static_cast<double>(centre[i] + ring + 1) * cell_size_) - coordinates[i]);
      }
    }
    if (reach == std::numeric_limits<double>::infinity()) return best;
    reach -= 1e-6 * cell_size_;
    if (reach > 0.0 && best_distance2 < reach * reach) return best;
    if (best_distance2 == std::numeric_limits<double>::infinity()) continue;
    // A point as near as the best so far lies within sqrt(best_distance2) of the query along every axis,
    // so in the block of cells that the box of that half-width touches (cell_of is monotone; the margins
    // cover the rounding of the square root, of the distances and of cell_of). Searching that block,
    // usually a few cells where the next ring would be 26, ends the query.
    const double half = std::sqrt(best_distance2) * (1.0 + 1e-6) + 1e-6 * cell_size_;
    const Cell low = cell_of(query - Vec3{half, half, half});
    const Cell high = cell_of(query + Vec3{half, half, half});
    for (std::int64_t x = low[0]; x <= high[0]; ++x) {
      for (std::int64_t y = low[1]; y <= high[1]; ++y) visit_column(x, y, low[2], high[2]);
    }
    return best;
  }
}

}  // namespace mesh567::numeric
