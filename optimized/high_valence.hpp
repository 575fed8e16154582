#pragma once
//! Phase 3 (ALGORITHM.md §3) on the flat-array mesh: every vertex of valence above 7 is split until it
//! has valence at most 7, each split peeling off a new valence-7 vertex; the new vertices are then
//! relaxed. Same result as reference::remove_high_valence, bit for bit.

#include <vector>

#include "core/phases/high_valence.hpp"
#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {

using mesh567::HighValenceOptions;
using mesh567::HighValenceResult;
using mesh567::PivotSplit;

//! Visits every vertex in ascending index, new ones included, and splits each of valence h > 7 with the
//! arcs of §3.2-3.3, then relaxes its new vertices (§3.4). Precondition: no deleted vertex and alpha > 0
//! (std::invalid_argument otherwise). O(sum of h) topology work plus O(k^2) relaxation per pivot.
HighValenceResult remove_high_valence(HalfEdgeMesh& mesh, const HighValenceOptions& options = {});

//! The same, for a caller that knows every vertex's valence: `valence` is mesh.valences().
HighValenceResult remove_high_valence(HalfEdgeMesh& mesh, std::vector<Index> valence,
                                      const HighValenceOptions& options);

}  // namespace mesh567::optimized
