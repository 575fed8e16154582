#pragma once
//! Phase 2 of the pipeline (ALGORITHM.md §2): 1-to-9 planar subdivision, every edge cut in three and
//! every face in nine, which separates every original vertex from every other by two valence-6 vertices.

#include "core/phases/subdivide.hpp"
#include "reference/openmesh_mesh.hpp"

namespace mesh567::reference {

using mesh567::SubdivideOptions;
using mesh567::SubdivideResult;

//! Replaces `mesh` by its 1-to-9 subdivision unless it is skipped (ALGORITHM.md §2.1). The original
//! vertices keep their indices, positions and valences; the 2E edge points and then the F face centres
//! are appended in the order of §2.2 and all have valence 6. Geometry is unchanged up to the rounding of
//! the new points' positions. Tombstones left by earlier phases are dropped (face numbering never
//! matters). Precondition: closed, manifold, oriented, no deleted vertices (std::invalid_argument
//! otherwise). O(F log F).
SubdivideResult subdivide_1_to_9(Mesh& mesh, const SubdivideOptions& options = {});

}  // namespace mesh567::reference
