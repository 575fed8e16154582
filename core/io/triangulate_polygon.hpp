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
//! An ear test looks only at the r reflex corners, and a failed one is repeated only when the corner's
//! neighbours change or the reflex corner inside its triangle turns convex: O(n log n) for a convex polygon
//! of n corners, O(n * r) for the usual one; at worst O(n * r^2) for a simple polygon and O(n^2 * r) for a
//! self-overlapping one. O(n) memory.
bool triangulate_polygon(std::span<const Vec3> positions, std::span<const VertexIndex> corners,
                         std::vector<Triangle>& out);

}  // namespace mesh567
