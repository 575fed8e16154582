#pragma once
//! rapidcheck generators of closed, simplicial, consistently outward-oriented triangle meshes that are
//! valid by construction, over the library's base shapes and random legal edits (core/generate/).
//!
//! Every generated mesh has non-degenerate, embedded geometry: no zero-area face, no two vertices at the
//! same position, no two faces crossing (every edit is checked against the whole mesh), and for
//! closed_mesh() no sliver (2·area ≥ 0.02·longest edge²) and no crease sharper than acos(−0.75) ≈ 139°
//! (the stress families go further). Vertices lie on or near an ellipsoid, a torus or a smoothed voxel
//! "pretzel" with `genus` holes, every component has positive volume (faces point outward). Vertex order,
//! face order and each face's first corner are shuffled, so tests cannot rely on a construction order.
//! Everything is a function of rapidcheck's random stream, hence replayable from the reported seed.

#include <rapidcheck.h>

#include <ostream>

#include "core/generate/closed_meshes.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567::verify {

//! A connected closed mesh of genus 0..10 (shrinks towards genus 0 and few edits). rapidcheck's size
//! controls the base resolution and the number of random legal edits (edge splits, flips and collapses):
//! at size 100 there are at most a few thousand faces.
rc::Gen<TriangleSoup> closed_mesh();

//! A connected closed mesh of exactly this genus (0 or more).
rc::Gen<TriangleSoup> closed_mesh_of_genus(int genus);

//! One of the stress families, chosen at random: a Platonic solid (tetrahedron, octahedron,
//! icosahedron), a bipyramid with apex valence 3..259, a closed mesh with a cluster of adjacent
//! valence-3 and -4 vertices (repeated 1-to-3 face splits and edge splits in one neighbourhood), or a
//! closed mesh with several high-valence vertices close together (edges collapsed into a few nearby
//! vertices).
rc::Gen<TriangleSoup> stress_mesh();

//! Two or three closed meshes side by side (translated apart, so still embedded), indices offset.
rc::Gen<TriangleSoup> several_components();

//! closed_mesh(), stress_mesh() or several_components().
rc::Gen<TriangleSoup> any_mesh();

// The deterministic shapes live in the library (core/generate/closed_meshes.hpp), for `mesh567 generate`.
using generate::bipyramid;
using generate::disjoint_union;
using generate::ellipsoid;
using generate::icosahedron;
using generate::octahedron;
using generate::pretzel;
using generate::tetrahedron;
using generate::torus;

}  // namespace mesh567::verify

namespace mesh567 {
//! How rapidcheck prints a counterexample: the counts, and for small meshes every position and face, so
//! a failure can be pasted into a regression test.
void showValue(const TriangleSoup& soup, std::ostream& os);
}  // namespace mesh567
