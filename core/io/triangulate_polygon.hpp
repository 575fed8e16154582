#pragma once
//! Ear clipping of one polygon face, as the readers do for OBJ, OFF and PLY faces with more than three
//! vertices.

#include <span>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567 {

//! Splits the polygon `corners` (indices into `positions`, in order, at least 3) into corners.size() - 2
//! triangles appended to `out`, keeping the polygon's orientation. The polygon is projected onto the
//! coordinate plane most aligned with its Newell normal (its best-fit plane); a corner is an ear when it is
//! strictly convex there and no other corner at a different position lies in or on its triangle.
//! Returns false, leaving `out` as it was, when the Newell normal is zero or no ear can be found (a
//! degenerate or self-overlapping polygon). Indices must be valid for `positions` (not checked).
//! O(n^2) for n corners in the worst case, O(n * r) with r reflex corners in the usual one.
bool triangulate_polygon(std::span<const Vec3> positions, std::span<const VertexIndex> corners,
                         std::vector<Triangle>& out);

}  // namespace mesh567
