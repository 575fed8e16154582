#pragma once
//! A face's corner positions in the canonical order of ALGORITHM.md, which the numeric kernel expects.

#include <array>
#include <cstddef>

#include "core/triangle_soup.hpp"

namespace mesh567::metrics {

//! The positions of t's corners rotated so that the smallest vertex index comes first (orientation kept;
//! the first of equal indices wins). Precondition: every index of t is below soup.positions.size().
inline std::array<Vec3, 3> canonical_corners(const TriangleSoup& soup, const Triangle& t) {
  std::size_t first = 0;
  if (t[1] < t[first]) first = 1;
  if (t[2] < t[first]) first = 2;
  return {soup.positions[t[first]], soup.positions[t[(first + 1) % 3]], soup.positions[t[(first + 2) % 3]]};
}

}  // namespace mesh567::metrics
