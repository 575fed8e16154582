#pragma once
//! Phase 4 (ALGORITHM.md §4) on the flat-array mesh: greedy 5-6-7-preserving QEM
//! edge collapse with flip passes when no collapse is left. Same collapses, flips, positions and stop
//! reason as reference::decimate.

#include "core/phases/decimate.hpp"
#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {

using mesh567::DecimateOptions;
using mesh567::DecimateResult;
using mesh567::kNoFlipPossible;
using mesh567::kTargetReached;

//! Decimates a closed 5-6-7 mesh in place (§4.4): collapses the allowed edge of smallest key
//! (cost, a, b) until the target is reached, running a flip pass (§4.5) whenever no collapse is allowed.
//! Deleted vertices stay tombstones (no compaction), so indices keep their meaning for enhancement.
//! Throws std::invalid_argument when a live vertex has valence outside 5..7, flip_flatness is not finite
//! or length_weight is negative or not finite. O(E) to start; per collapse
//! O(1) re-evaluations and O(log E) queue updates; per flip pass O(E).
DecimateResult decimate(HalfEdgeMesh& mesh, const DecimateOptions& options = {});

}  // namespace mesh567::optimized
