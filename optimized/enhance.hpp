#pragma once
//! Phase 5 (ALGORITHM.md §5) on the flat-array mesh: valence-safe flips that raise angles or regularise
//! valences, interleaved with tangential Laplacian relaxation and back-projection onto the input surface
//! under an orientation and angle guard, crease vertices sliding along their crease edges and the other
//! feature vertices fixed. Same faces and positions as reference::enhance, bit for bit.

#include "core/phases/enhance.hpp"
#include "core/phases/input_surface.hpp"
#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {

using mesh567::EnhanceOptions;
using mesh567::EnhanceResult;

//! Relaxes and back-projects every live non-feature vertex of `mesh` onto `input_surface` (§5.3-5.5), and
//! slides every crease vertex (§5.2) along its two input crease edges:
//! each iteration runs a flip pass (§5.5.1: valences kept in 5..7, flat, upright, smaller minimum angle
//! raised or valences nearer 6; one more pass after the last iteration), then proposes every move from
//! the positions at its start, then accepts them in ascending
//! vertex index under the guard (no face around the vertex may become degenerate, nor an upright one —
//! facing along its corners' input vertex normals — reversed, nor the star's smallest angle smaller), falling back to the projection of the
//! vertex's current position, or to no move. The number of reversed faces never increases.
//! Throws std::invalid_argument when a feature vertex is not at its input position, speed, slide_speed or
//! flip_flatness is not finite or iterations is negative.
//! O(V log V) for the first correspondences, then O(V log V) per iteration (the flip pass sorts edges).
//! Works on a dense copy of the live vertices and faces (O(V + F) more memory for the call), whose
//! flips it replays on `mesh` at the end: the mesh's slots and half-edges end as if flipped in place.
EnhanceResult enhance(HalfEdgeMesh& mesh, const InputSurface& input_surface, const EnhanceOptions& options = {});

}  // namespace mesh567::optimized
