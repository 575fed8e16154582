#pragma once
//! A bounding-volume hierarchy over a soup's triangles for exact nearest-triangle queries.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::metrics {

//! The answer of TriangleBvh::nearest.
struct NearestTriangle {
  std::uint32_t triangle = 0;    //!< index into the soup's triangles
  Vec3 point;                    //!< the closest point of that triangle (numeric::closest_point_on_triangle)
  double squared_distance = 0.0;  //!< squared_norm(query - point)
  double distance = 0.0;         //!< sqrt(squared_distance)
};

//! An immutable hierarchy of axis-aligned boxes over a copy of the soup's triangles (it keeps no reference
//! to the soup). The build splits each node at the median of its triangles' centroids along the longest
//! axis of their centroid box (lowest axis on a tie), centroids ordered by (coordinate, triangle index),
//! down to leaves of at most 8 triangles: the same soup gives the same tree on every machine.
class TriangleBvh {
 public:
  //! Builds the hierarchy. Throws std::invalid_argument unless require_measurable (soup_preconditions.hpp)
  //! accepts the soup. O(F log F) time, O(F) memory (about 100 bytes per triangle).
  explicit TriangleBvh(const TriangleSoup& soup);

  //! The triangle nearest to p and its closest point. The result is exactly that of a brute-force scan:
  //! the smallest (squared distance, corner indices sorted ascending, triangle index) over all triangles,
  //! each distance computed by numeric::closest_point_on_triangle on the corners in canonical order
  //! (smallest vertex index first). A tie goes by the corners before the soup's order, so that the answer
  //! does not depend on the order in which the soup lists its faces (ALGORITHM.md 0.1, 5.4).
  //! Precondition: p is finite. About O(log F) for points near the surface; O(F) in the worst case.
  NearestTriangle nearest(const Vec3& p) const;

  //! The smallest squared distance from p to a triangle none of whose corners is in `vertices` (sorted
  //! ascending), each computed as nearest() computes it; infinity when every triangle has one. For a
  //! certificate that the nearest triangle to points near p has a corner in `vertices`. Same cost as nearest().
  double squared_distance_avoiding(const Vec3& p, std::span<const VertexIndex> vertices) const;

  //! The corners of soup triangle `triangle` in canonical order. Precondition: triangle < triangle_count().
  std::array<Vec3, 3> corners(std::uint32_t triangle) const;

  std::size_t triangle_count() const { return slot_of_triangle_.size(); }

 private:
  //! 32 bytes, so that two nodes share a cache line; the float bounds are rounded outward.
  struct alignas(32) Node {
    std::array<float, 3> lo;
    std::array<float, 3> hi;
    //! Leaf (count > 0): the slots [first, first + count). Inner node (count == 0): the left child is the
    //! next node, the right child is node `first`.
    std::uint32_t first;
    std::uint32_t count;
  };

  struct BuildItem;
  void build(std::vector<BuildItem>& items, std::uint32_t begin, std::uint32_t end);

  std::vector<Node> nodes_;
  std::vector<std::array<Vec3, 3>> slot_corners_;  // canonical corners, in leaf order
  std::vector<std::uint32_t> slot_triangle_;       // soup triangle index of each slot
  std::vector<Triangle> slot_sorted_;              // each slot's corner indices, ascending: the tie-break
  std::vector<std::uint32_t> slot_of_triangle_;    // inverse of slot_triangle_
};

}  // namespace mesh567::metrics
