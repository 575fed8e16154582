#pragma once
//! Phase 4 of the pipeline: greedy 5-6-7-preserving decimation by edge collapse, with edge flips that
//! create new collapsible edges when none is left (ALGORITHM.md, section 4, is the normative text).

#include "core/phases/decimate.hpp"
#include "reference/openmesh_mesh.hpp"

namespace mesh567::reference {

using mesh567::DecimateOptions;
using mesh567::DecimateResult;
using mesh567::kNoFlipPossible;
using mesh567::kTargetReached;

//! Decimates a closed 5-6-7 mesh in place, keeping it closed, manifold and 5-6-7 after every collapse
//! and flip. Vertices are deleted (status flag) but never garbage-collected; a collapse keeps the
//! smaller-index endpoint (the pinned one if one is pinned, the one the placement is at after a crease
//! slide) and deletes the other.
//! Throws std::invalid_argument when the mesh has a boundary or a live vertex of valence outside 5..7, or
//! when flip_flatness is not finite, length_weight or slide_tolerance is negative or not finite.
//! Cost: O(E log E) to build the queue, O(log E) per collapse (a bounded number of edges re-evaluated,
//! valences being at most 7), O(E log E) per flip pass (the sort; O(1) work per edge).
DecimateResult decimate(Mesh& mesh, const DecimateOptions& options = {});

}  // namespace mesh567::reference
