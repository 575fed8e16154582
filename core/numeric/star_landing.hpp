#pragma once
//! Where a point lands on a reference surface near a vertex, and which surface vertex it then belongs to
//! (ALGORITHM.md §0.3 "Star landing"): the corner of the triangle the point landed on, so that the star
//! of the new correspondence contains the point and projecting it there again leaves it in place.

#include "core/numeric/surface_stars.hpp"
#include "core/vec3.hpp"

namespace mesh567::numeric {

struct StarLanding {
  Vec3 point;                 //!< the closest point found
  double distance2 = 0.0;     //!< squared_norm(q - point)
  VertexIndex corner = 0;     //!< the landing triangle's corner nearest to point
};

//! Of t's corners, the one nearest to `point` (squared_norm(p[k] - point)), the smaller index on a tie:
//! the *corner* a point landed on triangle t belongs to (ALGORITHM.md §0.3).
VertexIndex nearest_corner_of(const Triangle& t, const Vec3& point, const std::vector<Vec3>& p);

//! SurfaceStars::project(q, j) (the same point and squared distance, the earlier triangle on a tie), and
//! the corner of the triangle it chose with the smallest squared_norm(corner - point), the smaller index
//! on a tie. Precondition: j has a star triangle. O(star size).
StarLanding land_on_star(const SurfaceStars& stars, const Vec3& q, VertexIndex j);

}  // namespace mesh567::numeric
