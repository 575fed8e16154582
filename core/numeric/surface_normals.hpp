#pragma once
//! Which way a reference surface faces near each of its vertices (ALGORITHM.md §0.3 "Surface normals"):
//! what enhancement compares a mesh face's orientation with, so that it can tell a face that decimation
//! folded over (it faces into the surface) from one that faces out, as the input does there.

#include <vector>

#include "core/numeric/surface_stars.hpp"
#include "core/vec3.hpp"

namespace mesh567::numeric {

//! For every surface vertex j, the sum of the area vectors (face_geometry.hpp) of j's star triangles
//! in the order SurfaceStars::triangles gives them, the zero vector first, divided per component by its
//! norm; the zero vector for a vertex without triangles or whose sum is zero. O(n).
std::vector<Vec3> vertex_normals(const SurfaceStars& stars);

//! True when the face with canonical corners p0, p1, p2 faces the way `direction` points:
//! dot(area_vector(p0, p1, p2), direction) > 0. A zero area vector or direction faces no way.
bool faces_along(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& direction);

}  // namespace mesh567::numeric
