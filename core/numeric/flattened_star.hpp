#pragma once
//! High-valence relaxation in the pivot's flattened star (ALGORITHM.md §3.4): the new vertices are
//! relaxed in a plane the star is unfolded into and then lifted onto the star's own triangles, so they
//! end on the surface the star covers whatever its shape. (Relaxing in space and projecting back can drop
//! a vertex onto the pivot or onto a crease of a sharp cone, giving a zero-area face.)

#include <cstddef>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace mesh567::numeric {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

//! A neighbour of a new vertex as the relaxation sees it: the pivot, ring vertex r_j or new vertex u_i.
struct StarVertex {
  enum class Kind { pivot, ring, added };
  Kind kind = Kind::pivot;
  std::size_t index = 0;
  friend bool operator==(const StarVertex&, const StarVertex&) = default;
};

//! The star unfolded around the pivot: ring vertex j at its true distance from the pivot, the corner
//! angles at the pivot scaled to sum to 2π. Empty when that is not a fan of triangles turning the same way
//! (a zero spoke, a zero angle sum, or a scaled corner angle of π or more).
std::vector<Vec2> unfolded_ring(const Vec3& pivot, std::span<const Vec3> ring);

//! The ring on the unit circle at equal angles: the fallback plane, convex, so it holds every relaxed point.
std::vector<Vec2> regular_ring(std::size_t ring_size);

//! The new vertices' plane positions after `iterations` Jacobi steps of u ← (α·u + Σ neighbours) / (α + deg)
//! from the origin (the pivot), neighbours summed in the order given (ascending mesh index).
std::vector<Vec2> relax_in_plane(const std::vector<std::vector<StarVertex>>& neighbours, std::span<const Vec2> ring_plane,
                                 double alpha, int iterations);

//! A point of the plane in sector j (the triangle O, R_j, R_{j+1}) by its barycentric coordinates on R_j
//! and R_{j+1}.
struct Sector {
  std::size_t index = 0;
  double ring_j = 0.0;
  double ring_next = 0.0;
  //! The smallest barycentric coordinate: >= 0 exactly when the sector holds the point.
  double least() const;
};

//! The pivot's star (pivot, ring read from its smallest index) and the two planes it may be relaxed in.
class FlattenedStar {
 public:
  FlattenedStar(const Vec3& pivot, std::span<const Vec3> ring);

  //! The new vertices relaxed in one plane and lifted onto the star.
  struct Relaxed {
    std::span<const Vec2> plane;  //!< the ring's plane points used (the unfolded or the regular ring)
    std::vector<Vec2> in_plane;
    std::vector<Vec3> positions;
  };
  //! Relaxed in the unfolded ring, or in the regular one when the star does not unfold or a relaxed point
  //! falls outside it.
  Relaxed relax(const std::vector<std::vector<StarVertex>>& neighbours, double alpha, int iterations) const;

  //! The first sector of `plane` holding u, else the one u is least outside of, the earlier on a tie.
  static Sector locate(const Vec2& u, std::span<const Vec2> plane);

  const Vec3& pivot() const { return pivot_; }
  std::span<const Vec3> ring() const { return ring_; }

 private:
  Vec3 lift(const Sector& s) const;

  Vec3 pivot_;
  std::span<const Vec3> ring_;
  std::vector<Vec2> unfolded_;
  std::vector<Vec2> regular_;
};

}  // namespace mesh567::numeric
