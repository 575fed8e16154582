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

//! The new vertices' positions on the star (pivot, ring[j], ring[j + 1 mod L]): relaxed in the unfolded
//! ring, or in the regular one when the star does not unfold or a relaxed point falls outside it.
std::vector<Vec3> relax_on_star(const std::vector<std::vector<StarVertex>>& neighbours, const Vec3& pivot,
                                std::span<const Vec3> ring, double alpha, int iterations);

}  // namespace mesh567::numeric
