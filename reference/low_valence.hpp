#pragma once
//! Phase 1 of the pipeline (ALGORITHM.md §1): replaces the star of every valence-3 and valence-4 vertex
//! by a zero-error refinement pattern (reference/patterns/), so that afterwards no vertex has valence
//! below 5.

#include <array>
#include <cstddef>
#include <vector>

#include "core/exact_rational.hpp"
#include "core/triangle_soup.hpp"
#include "reference/openmesh_mesh.hpp"

namespace mesh567::reference {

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
  std::size_t input_vertices = 0;   //!< vertices before the phase; new vertex i has index input_vertices + i
  std::size_t valence3_replaced = 0;
  std::size_t valence4_replaced = 0;
  std::vector<Provenance> provenance;  //!< one per new vertex, in creation order
  std::size_t faces_after = 0;
};

//! Visits the vertices in ascending index and replaces the star of each one that has valence 3 or 4 at
//! its visit. Afterwards every vertex has valence ≥ 5, no vertex has lost valence, original vertices
//! have not moved, and every new vertex lies exactly (in rationals) on an input face, at the position
//! ALGORITHM.md §1.5 computes from its provenance. New vertices are created with valence 5–7; a later
//! pattern at a neighbouring low-valence vertex may raise one to 8 (phase 3 removes it).
//! Precondition: `mesh` is closed, manifold, oriented, without deleted vertices (std::invalid_argument
//! otherwise). O(V) time and memory for the patterns plus O(F) to set up face hosts.
LowValenceResult remove_low_valence(Mesh& mesh);

}  // namespace mesh567::reference
