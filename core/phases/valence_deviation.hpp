#pragma once
//! Enhancement's regularity test for a flip (ALGORITHM.md §5.5.1 rule 6), written once for both
//! implementations: it needs the four valences only.

#include <cstddef>

namespace mesh567 {

//! Whether flipping edge (x, y) into (o1, o2) strictly lowers D = Σ (d − 6)² over the four vertices,
//! given their valences before the flip (x and y lose a neighbour, o1 and o2 gain one). A flip that
//! does keeps every valence in 5..7 when they all were (ALGORITHM.md §5.5.1 shows why).
constexpr bool flip_lowers_valence_deviation(std::size_t x, std::size_t y, std::size_t o1, std::size_t o2) {
  const auto square = [](long d) { return (d - 6) * (d - 6); };
  const auto d = [](std::size_t valence) { return static_cast<long>(valence); };
  const long before = ((square(d(x)) + square(d(y))) + square(d(o1))) + square(d(o2));
  const long after = ((square(d(x) - 1) + square(d(y) - 1)) + square(d(o1) + 1)) + square(d(o2) + 1);
  return after < before;
}

}  // namespace mesh567
