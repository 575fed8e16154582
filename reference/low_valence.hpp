#pragma once
//! Phase 1 of the pipeline (ALGORITHM.md §1): replaces the star of every valence-3 and valence-4 vertex
//! by a zero-error refinement pattern (reference/patterns/), so that afterwards no vertex has valence
//! below 5.

#include "core/phases/low_valence.hpp"
#include "reference/openmesh_mesh.hpp"

namespace mesh567::reference {

using mesh567::LowValenceResult;
using mesh567::Provenance;

//! Visits the vertices in ascending index and replaces the star of each one that has valence 3 or 4 at
//! its visit. Afterwards every vertex has valence ≥ 5, no vertex has lost valence, original vertices
//! have not moved, and every new vertex lies exactly (in rationals) on an input face, at the position
//! ALGORITHM.md §1.5 computes from its provenance. New vertices are created with valence 5–7; a later
//! pattern at a neighbouring low-valence vertex may raise one to 8 (phase 3 removes it).
//! Precondition: `mesh` is closed, manifold, oriented, without deleted vertices (std::invalid_argument
//! otherwise). O(V) time and memory for the patterns plus O(F) to set up face hosts.
LowValenceResult remove_low_valence(Mesh& mesh);

}  // namespace mesh567::reference
