#pragma once
//! Whether a face is inverted against a reference surface (issue #11's definition): the one test that the
//! quality metric counts and that enhancement's guard refuses to create (ALGORITHM.md 5.4).

#include "core/metrics/triangle_bvh.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/vec3.hpp"

namespace mesh567::metrics {

//! True when the area vector of the face with canonical corners p0, p1, p2 (ALGORITHM.md 0.3) has a
//! negative dot product with the area vector of the reference triangle nearest to its centroid
//! `(p0 + p1) + p2` divided by 3 (TriangleBvh::nearest: the smallest squared distance, then the smallest
//! triangle index). A zero-area face is never inverted. O(log F) for a face near the surface.
inline bool is_inverted(const TriangleBvh& reference, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const NearestTriangle nearest = reference.nearest((p0 + p1 + p2) / 3.0);
  const std::array<Vec3, 3> r = reference.corners(nearest.triangle);
  return dot(numeric::area_vector(p0, p1, p2), numeric::area_vector(r[0], r[1], r[2])) < 0.0;
}

}  // namespace mesh567::metrics
