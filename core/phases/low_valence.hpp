#pragma once
//! Phase 1's report (ALGORITHM.md §1), one definition for reference::remove_low_valence and
//! optimized::remove_low_valence, which return exactly the same thing.

#include <array>
#include <cstddef>
#include <vector>

#include "core/exact_rational.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567 {

//! Where a new vertex lies on the input surface: in the input face whose vertex indices, sorted
//! ascending, are `host`, at exact barycentric coordinates `bary` over host[0], host[1], host[2] (all
//! ≥ 0, summing to 1). A point on an input edge has a zero coordinate; its host is the input face of
//! the sector it was created in (ALGORITHM.md §1.4).
struct Provenance {
  std::array<VertexIndex, 3> host{};
  std::array<Rational, 3> bary;

  friend bool operator==(const Provenance&, const Provenance&) = default;
};

struct LowValenceResult {
  std::size_t input_vertices = 0;  //!< vertices before the phase; new vertex i has index input_vertices + i
  std::size_t valence3_replaced = 0;
  std::size_t valence4_replaced = 0;
  std::vector<Provenance> provenance;  //!< one per new vertex, in creation order
  std::size_t faces_after = 0;

  friend bool operator==(const LowValenceResult&, const LowValenceResult&) = default;
};

}  // namespace mesh567
