#pragma once
//! Closed, simplicial, consistently outward-oriented triangle meshes that are valid by construction: the
//! deterministic base shapes, and random legal edits of them driven by a seeded std::mt19937_64 (the
//! property tests' generators draw the seeds; `mesh567 generate` takes one from its user).
//!
//! Every mesh has non-degenerate, embedded geometry: no zero-area face, no two vertices at the same
//! position, no two faces crossing (every edit is checked against the whole mesh). Vertices lie on or near
//! an ellipsoid, a torus or a smoothed voxel "pretzel" with `genus` holes; every component has positive
//! volume (faces point outward). A seed gives the same mesh with every standard library: bounded draws are
//! written out by hand (`draw`), not taken from std::uniform_int_distribution.

#include <cstddef>
#include <random>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::generate {

//! A number in 0..bound−1 from the generator (bound ≥ 1), the same with every standard library.
std::size_t draw(std::mt19937_64& rng, std::size_t bound);

//! Regular solids centred at the origin, circumradius 1.
TriangleSoup tetrahedron();
TriangleSoup octahedron();
TriangleSoup icosahedron();

//! A ring of `apex_valence` (≥ 3) vertices on the unit circle in the z = 0 plane and two apices at
//! z = ±1: the apices have valence apex_valence, the ring vertices valence 4.
TriangleSoup bipyramid(int apex_valence);

//! Genus 0: the octahedron with every face split into subdivisions² faces, projected onto the ellipsoid
//! with radii (1, 0.8, 0.6). 8·subdivisions² faces; subdivisions ≥ 1.
TriangleSoup ellipsoid(int subdivisions);

//! Genus 1: a torus of radii 1 and 0.35, `major_segments` (≥ 3) around the axis and `minor_segments`
//! (≥ 3) around the tube, each quad split into two faces.
TriangleSoup torus(int major_segments, int minor_segments);

//! Any genus ≥ 0: the boundary of a voxel plate with `genus` square holes in a row (each hole and each bar
//! `resolution` ≥ 1 voxels wide, the plate `resolution` voxels thick), every square split into two faces
//! and the vertices smoothed a little so the surface is not all right angles. Unit voxels. The face count
//! is resolution² times that at resolution 1.
TriangleSoup pretzel(int genus, int resolution);

//! A deterministic base of the given genus; `level` (0..) sets the resolution, `variant` picks between
//! the smooth parametric surface (genus 0 and 1) and the pretzel.
TriangleSoup base_surface(int genus, int level, bool variant);

//! `edits` random legal edge splits, flips and midpoint collapses anywhere on the mesh (an illegal pick
//! is skipped). Precondition: `base` closed, valid and embedded. O(edits · F).
TriangleSoup randomly_edited(const TriangleSoup& base, int edits, std::mt19937_64& rng);

//! Splits faces and edges again and again in one neighbourhood, so valence-3 and -4 vertices end up next
//! to each other (two valence-3 vertices are never adjacent outside a tetrahedron).
TriangleSoup with_low_valence_cluster(const TriangleSoup& base, int splits, std::mt19937_64& rng);

//! Collapses edges into `centres` vertices near each other, keeping their positions, so each grows a fan.
TriangleSoup with_high_valence_cluster(const TriangleSoup& base, int centres, int collapses, std::mt19937_64& rng);

//! Renumbers vertices and faces and rotates every face's corners at random; the mesh stays the same, so
//! nothing can rely on a construction order.
TriangleSoup shuffled(const TriangleSoup& soup, std::mt19937_64& rng);

//! The two soups side by side as one soup: b's vertex indices are offset by a's vertex count and b's
//! positions by `offset`. Colours are kept only when both soups have them.
TriangleSoup disjoint_union(const TriangleSoup& a, const TriangleSoup& b, const Vec3& offset);

//! The parts (at least one) as one soup, each translated along x past the previous ones with a gap of a
//! quarter of its bounding-box diagonal, so the union stays embedded.
TriangleSoup side_by_side(const std::vector<TriangleSoup>& parts);

}  // namespace mesh567::generate
