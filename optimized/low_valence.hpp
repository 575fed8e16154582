#pragma once
//! Phase 1 (ALGORITHM.md §1) on the flat-array mesh: replaces the star of every valence-3 and valence-4
//! vertex by its zero-error pattern, so that no vertex has valence below 5. Same result as
//! reference::remove_low_valence, vertex for vertex and bit for bit.

#include <array>
#include <cstddef>
#include <vector>

#include "core/exact_rational.hpp"
#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {

//! A new vertex's place on the input surface: input face `host` (its vertex indices ascending) and
//! exact barycentric coordinates over host[0], host[1], host[2] (ALGORITHM.md §1.4).
struct Provenance {
  std::array<Index, 3> host{};
  std::array<Rational, 3> bary;

  friend bool operator==(const Provenance&, const Provenance&) = default;
};

struct LowValenceResult {
  std::size_t input_vertices = 0;  //!< new vertex i has index input_vertices + i
  std::size_t valence3_replaced = 0;
  std::size_t valence4_replaced = 0;
  std::vector<Provenance> provenance;  //!< one per new vertex, in creation order
  std::size_t faces_after = 0;
};

//! Visits vertices 0 .. V-1 in ascending order and refines the star of each one of valence 3 or 4 at its
//! visit (§1.2-1.6). Precondition: no tombstones (std::invalid_argument otherwise). O(V) plus the size of
//! the patterns; new faces and edges reuse the slots of the star they replace.
LowValenceResult remove_low_valence(HalfEdgeMesh& mesh);

}  // namespace mesh567::optimized
