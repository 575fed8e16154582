#pragma once
//! A face's corner positions in the canonical order of ALGORITHM.md, which the numeric kernel expects.

#include <array>
#include "core/canonical_triangle.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567::metrics {

//! The positions of t's corners rotated so that the smallest vertex index comes first (orientation kept;
//! the first of equal indices wins). Precondition: every index of t is below soup.positions.size().
inline std::array<Vec3, 3> canonical_corners(const TriangleSoup& soup, const Triangle& t) {
  const Triangle c = canonical(t);
  return {soup.positions[c[0]], soup.positions[c[1]], soup.positions[c[2]]};
}

}  // namespace mesh567::metrics
