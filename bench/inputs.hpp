#pragma once
// The benchmark inputs, built outside every timed loop and deterministic (fixed seeds): geodesic
// spheres and tori of any genus whose connectivity is made irregular by random legal edge flips (so that
// they have valence-3/4 and high-valence vertices like scanned meshes), CGAL's real meshes, and those
// meshes refined by midpoint subdivision.

#include <cstdint>
#include <string>

#include "core/triangle_soup.hpp"

namespace mesh567::bench {

//! The icosahedron with every face cut into frequency^2 triangles, projected onto the unit sphere:
//! 20 * frequency^2 faces, valences 5 and 6.
TriangleSoup icosphere(int frequency);

//! A closed surface of genus `genus` (>= 1) of about `faces` faces: the boundary of a plate of `genus`
//! unit squares in a row (0.2 thick), each with a round hole of radius 0.25, its rims and outer edge
//! rounded by half circles, so the surface is smooth apart from the plate's four corners. Every vertex is
//! then displaced by up to a tenth of its shortest edge in each coordinate (seeded by `seed`), so that no
//! two faces are coplanar; faces point outward. Throws std::invalid_argument for a genus below 1.
TriangleSoup noisy_torus(int genus, std::size_t faces, std::uint64_t seed);

//! Flips about `fraction` of the edges at random, each only if it keeps the mesh simplicial, every
//! valence >= 3, and both new faces turned by less than 60 degrees from the old ones.
TriangleSoup irregular(const TriangleSoup& soup, double fraction, std::uint64_t seed);

//! The face count of icosphere(frequency) closest to `faces`.
int icosphere_frequency(std::size_t faces);

//! The benchmarks' standard input: icosphere of about `faces` faces with 3% of its edges tried for a
//! flip, which leaves about 1% valence-3/4 and 2% high-valence vertices (the paper's models have a few
//! percent of each), so that every conversion phase has work and 1-to-9 subdivision runs.
TriangleSoup irregular_sphere(std::size_t faces);

//! The benchmarks' torus of genus `genus`: noisy_torus with 3% of its edges tried for a flip, like
//! irregular_sphere.
TriangleSoup irregular_torus(int genus, std::size_t faces);

//! `levels` flat 1-to-4 splits: each face is cut at its edges' midpoints (exactly (a + b) / 2, so the
//! surface does not move) into four, multiplying the face count by 4^levels. Deterministic.
TriangleSoup midpoint_subdivision(const TriangleSoup& soup, int levels);

//! A closed CGAL mesh from MESH567_BENCH_MESH_DIR (e.g. "bunny00"); empty when it is missing.
TriangleSoup cgal_mesh(const std::string& name);

}  // namespace mesh567::bench
