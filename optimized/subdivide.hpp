#pragma once
//! Phase 2 (ALGORITHM.md §2) on the flat-array mesh: 1-to-9 subdivision, built directly into the
//! refined arrays (no face-by-face insertion). Same vertices, positions and faces as
//! reference::subdivide_1_to_9.

#include <vector>

#include "core/phases/subdivide.hpp"
#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {

using mesh567::SubdivideOptions;
using mesh567::SubdivideResult;

//! Replaces `mesh` by its 1-to-9 subdivision unless no vertex has valence above 7 and `force` is off
//! (§2.1). Vertices V + 2e, V + 2e + 1 are the edge points of the e-th edge (a < b) in lexicographic
//! order, V + 2E + f the centre of the f-th face in lexicographic order of its rotated triple (§2.2).
//! Tombstones of earlier phases are dropped. Precondition: no deleted vertex (std::invalid_argument).
//! O(V + F): the orders come from the vertex order and per-vertex sorts of at most valence entries.
SubdivideResult subdivide_1_to_9(HalfEdgeMesh& mesh, const SubdivideOptions& options = {});

//! The same, for a caller that knows every vertex's valence: `valence` is mesh.valences() on entry and on
//! return, for the mesh as it is then (the original vertices keep theirs, the new ones have 6, §2.3).
SubdivideResult subdivide_1_to_9(HalfEdgeMesh& mesh, std::vector<Index>& valence, const SubdivideOptions& options);

}  // namespace mesh567::optimized
