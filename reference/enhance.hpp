#pragma once
//! Phase 5 of the pipeline: a length pass of collapses and splits that keep 5-6-7, valence-safe edge flips
//! that raise angles or regularise valences, interleaved with tangential Laplacian relaxation and
//! back-projection onto the input surface, guarded so that no face turns to face into the surface and no
//! star's smallest angle shrinks, feature vertices on one crease line sliding along it and the other
//! feature vertices held fixed (ALGORITHM.md, section 5, is the normative text).

#include "core/phases/enhance.hpp"
#include "core/phases/input_surface.hpp"
#include "reference/openmesh_mesh.hpp"

namespace mesh567::reference {

using mesh567::EnhanceOptions;
using mesh567::EnhanceResult;

//! Relaxes and back-projects every live vertex of `mesh` onto `input_surface`, except the feature
//! vertices: pipeline vertex i is one when i < input vertex count and input_surface.features()[i]; the
//! conversion phases keep input vertex i as vertex i at its input position, and decimation keeps it
//! there when it is pinned (DecimateOptions::pinned). A feature vertex that is a crease vertex
//! (input_surface.creases()[i]) moves toward its neighbours' centroid at slide_speed, but only to the
//! nearest point of its two input crease edges (5.5.2); the other feature vertices stay fixed. Every
//! vertex has a correspondence, an input vertex whose star it lies on; a face is upright when it faces
//! along the sum of its corners' input vertex normals there (ALGORITHM.md 5.4). Each iteration first, when
//! options.equalise_lengths, collapses short edges and splits long ones (5.5.0: a free vertex into any
//! neighbour, a crease vertex into a feature neighbour along a crease edge of the mesh, a fixed vertex
//! never, no feature vertex moved; a split between two free vertices, or two features across a non-crease
//! edge; each with the flip that keeps every valence in 5..7, the face count within 0.99..1.04 of its count at
//! the start; a collapse deletes its removed vertex, a split appends its new one); then it flips, in
//! ascending vertex-pair order, every
//! edge whose flip keeps all valences in 5..7, stays flat and upright and raises the smaller minimum angle
//! of its two faces or brings the valences of its four vertices nearer 6 (5.5.1; one more pass follows
//! the last iteration); then it proposes every move from the state at its start and accepts them in
//! ascending vertex index under a guard (5.5.2): a move that would make a face around the vertex
//! degenerate (face_geometry.hpp) or an upright one reversed, or the
//! star's smallest angle smaller, is replaced by the projection of the vertex's current position, or
//! refused (counted in rejected_moves).
//! Guarantees: only flips, splits and collapses change the face list, so a 5-6-7 mesh stays 5-6-7 with
//! the same genus, and without equalise_lengths the vertex set and face count are kept; feature vertices
//! are never created, fixed ones never deleted (a crease vertex only by a length-pass collapse, after
//! which it is not live); fixed feature vertices are bitwise unmoved and crease vertices
//! stay on their crease edges; no accepted move, flip, split or collapse
//! makes a face degenerate, hence a mesh that validate() accepts stays valid; the number of reversed
//! faces never increases (so a mesh with none keeps none). A vertex that ever moved lies on an input triangle
//! (up to the rounding of the closest-point formula); one whose moves were all refused keeps its position.
//! Throws std::invalid_argument when a feature vertex is not at its input position, speed, slide_speed or
//! flip_flatness is not finite or iterations is negative (the input surface was validated when it was analysed).
//! O(V log V) to find the first correspondences, then O(V log V) per iteration (the length and flip
//! passes sort the edges).
EnhanceResult enhance(Mesh& mesh, const InputSurface& input_surface, const EnhanceOptions& options = {});

}  // namespace mesh567::reference
