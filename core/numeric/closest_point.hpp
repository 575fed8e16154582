#pragma once
//! The closest point of a triangle to a point, by the Voronoi-region formula (vertex, edge and face
//! regions tested in a fixed order with fixed arithmetic), so that both implementations get the same bits.

#include "core/vec3.hpp"

namespace mesh567::numeric {

//! The point of triangle (a, b, c) nearest to p; corners in canonical order (smallest vertex index first).
//! With ab = b - a, ac = c - a and d1 = dot(ab, p - a), d2 = dot(ac, p - a), d3 = dot(ab, p - b),
//! d4 = dot(ac, p - b), d5 = dot(ab, p - c), d6 = dot(ac, p - c), the regions are tried in this order and
//! the first that matches gives the result:
//!   1. d1 <= 0 and d2 <= 0                                   -> a
//!   2. d3 >= 0 and d4 <= d3                                  -> b
//!   3. vc = d1*d4 - d3*d2; vc <= 0, d1 >= 0, d3 <= 0         -> a + (d1 / (d1 - d3)) * ab
//!   4. d6 >= 0 and d5 <= d6                                  -> c
//!   5. vb = d5*d2 - d1*d6; vb <= 0, d2 >= 0, d6 <= 0         -> a + (d2 / (d2 - d6)) * ac
//!   6. va = d3*d6 - d5*d4; va <= 0, d4 - d3 >= 0, d5 - d6 >= 0
//!        -> b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)
//!   7. s = (va + vb) + vc; if s > 0: a + (vb / s) * ab + (vc / s) * ac  (sums left to right)
//!   8. otherwise (a degenerate triangle reaching no region above): the nearest of the clamped projections
//!      onto the edges ab, bc, ca (segment_closest_point), earlier one on a tie of squared distance.
//! Scalars times vectors are component-wise (s*v.x, s*v.y, s*v.z).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

//! The point of segment [a, b] nearest to p: t = dot(p - a, b - a) / squared_norm(b - a) clamped to
//! [0, 1] (a when the segment has zero length), result a + t * (b - a).
Vec3 segment_closest_point(const Vec3& p, const Vec3& a, const Vec3& b);

}  // namespace mesh567::numeric
