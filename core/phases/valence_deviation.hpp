#pragma once
//! How far valences are from the regular 6, written once for both implementations: enhancement's
//! regularity test for a flip (ALGORITHM.md §5.5.1 rule 6) and decimation's regularity factor (§4.3).
//! Both need the valences only.

#include <cstddef>

namespace mesh567 {

//! A vertex's valence deviation (d − 6)².
constexpr long valence_deviation(long d) { return (d - 6) * (d - 6); }

//! Whether flipping edge (x, y) into (o1, o2) strictly lowers D = Σ (d − 6)² over the four vertices,
//! given their valences before the flip (x and y lose a neighbour, o1 and o2 gain one). A flip that
//! does keeps every valence in 5..7 when they all were (ALGORITHM.md §5.5.1 shows why).
constexpr bool flip_lowers_valence_deviation(std::size_t x, std::size_t y, std::size_t o1, std::size_t o2) {
  const auto d = [](std::size_t valence) { return static_cast<long>(valence); };
  const long before = ((valence_deviation(d(x)) + valence_deviation(d(y))) + valence_deviation(d(o1))) +
                      valence_deviation(d(o2));
  const long after = ((valence_deviation(d(x) - 1) + valence_deviation(d(y) - 1)) + valence_deviation(d(o1) + 1)) +
                     valence_deviation(d(o2) + 1);
  return after < before;
}

}  // namespace mesh567
