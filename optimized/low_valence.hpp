#pragma once
//! Phase 1 (ALGORITHM.md §1) on the flat-array mesh: replaces the star of every valence-3 and valence-4
//! vertex by its zero-error pattern, so that no vertex has valence below 5. Same result as
//! reference::remove_low_valence, vertex for vertex and bit for bit.

#include "core/phases/low_valence.hpp"
#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {

using mesh567::LowValenceResult;
using mesh567::Provenance;

//! Visits vertices 0 .. V-1 in ascending order and refines the star of each one of valence 3 or 4 at its
//! visit (§1.2-1.6). Precondition: no tombstones (std::invalid_argument otherwise). O(V) plus the size of
//! the patterns; new faces and edges reuse the slots of the star they replace.
LowValenceResult remove_low_valence(HalfEdgeMesh& mesh);

}  // namespace mesh567::optimized
