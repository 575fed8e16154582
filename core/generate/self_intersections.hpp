#pragma once
//! A brute-force embedding check for the generators' tests: whether two faces of a soup cross.

#include <array>
#include <cstddef>
#include <optional>
#include <utility>

#include "core/triangle_soup.hpp"

namespace mesh567::generate {

//! Whether triangles s (corners p) and t (corners q) intersect other than in what they share; the vertex
//! ids say what is shared. Pairs sharing an edge, and coplanar overlaps, count as not crossing.
bool triangles_cross(const std::array<Vec3, 3>& p, const Triangle& s, const std::array<Vec3, 3>& q, const Triangle& t);

//! The first pair of faces (by index) that intersect other than in what they share, if any. Checks every
//! pair of faces without a common vertex (does an edge of one cross the other?) and every pair with exactly
//! one (does the edge opposite the shared vertex cross the other face?); pairs sharing an edge and coplanar
//! overlaps are not examined. Bounding boxes prune the pairs; worst case O(F²).
std::optional<std::pair<std::size_t, std::size_t>> first_self_intersection(const TriangleSoup& soup);

}  // namespace mesh567::generate
