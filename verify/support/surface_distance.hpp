#pragma once
//! "On the input surface", checked by brute force over every triangle (independent of the BVH and of the
//! correspondences the pipeline keeps): what ALGORITHM.md §3.4, §4.7 and §5.6 promise about positions.

#include <cstddef>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::verify {

//! The length of the diagonal of the positions' axis-aligned bounding box. Precondition: positions.
double bounding_box_diagonal(const TriangleSoup& soup);

//! The distance from p to the nearest point of any triangle of `surface`, measured in extended precision
//! so that slivers do not distort it. O(F).
double distance_to_surface(const Vec3& p, const TriangleSoup& surface);

//! Whether p is within `tolerance` of some triangle of `surface`: distance_to_surface(p, surface) <=
//! tolerance, without measuring the triangles whose bounding box is clearly farther. O(F), fast.
bool within_distance_of_surface(const Vec3& p, const TriangleSoup& surface, double tolerance);

//! Indices of the positions of `mesh` farther than relative_tolerance × the diagonal of `surface` from
//! `surface`. O(V · F): small meshes only.
std::vector<std::size_t> positions_off_surface(const TriangleSoup& mesh, const TriangleSoup& surface,
                                               double relative_tolerance = 1e-9);

}  // namespace mesh567::verify
