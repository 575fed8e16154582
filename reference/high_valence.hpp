#pragma once
//! Phase 3 of the pipeline (ALGORITHM.md §3): removes every vertex of valence above 7 by repeated vertex
//! splits, each of which peels off a new valence-7 vertex.

#include "core/phases/high_valence.hpp"
#include "reference/openmesh_mesh.hpp"

namespace mesh567::reference {

using mesh567::HighValenceOptions;
using mesh567::HighValenceResult;
using mesh567::PivotSplit;

//! Visits every vertex in ascending index (new vertices included) and splits each one of valence h > 7
//! at its visit until it has valence ≤ 7 (ALGORITHM.md §3.1–3.3): it ends with valence h − 3k ∈ {5, 6, 7}
//! next to k = floor((h − 2) / 3) − 1 new valence-7 vertices, each ring vertex gains at most one edge, and
//! no face or position outside the pivot's closed star changes except the new vertices' (relaxed with
//! the pivot and ring fixed, §3.4). After subdivide_1_to_9 every ring vertex has valence 6 and belongs
//! to one pivot's ring only, so the result is a 5-6-7 mesh; on other inputs a ring vertex may exceed 7.
//! Precondition: closed, manifold, oriented, no deleted vertices (std::invalid_argument otherwise).
//! O(Σ h) topology work plus O(k²) relaxation per pivot of k new vertices.
HighValenceResult remove_high_valence(Mesh& mesh, const HighValenceOptions& options = {});

}  // namespace mesh567::reference
