#pragma once
// The benchmark inputs, built outside every timed loop and deterministic (fixed seeds): geodesic
// spheres and tori whose connectivity is made irregular by random legal edge flips (so that they have
// valence-3/4 and high-valence vertices like scanned meshes), and CGAL's real meshes.

#include <cstdint>
#include <string>

#include "core/triangle_soup.hpp"

namespace mesh567::bench {

//! The icosahedron with every face cut into frequency^2 triangles, projected onto the unit sphere:
//! 20 * frequency^2 faces, valences 5 and 6.
TriangleSoup icosphere(int frequency);

//! A torus (radii 1 and 0.4) of major * minor * 2 faces with its vertices displaced by up to `noise`
//! times the edge length.
TriangleSoup noisy_torus(int major, int minor, double noise, std::uint64_t seed);

//! Flips about `fraction` of the edges at random, each only if it keeps the mesh simplicial, every
//! valence >= 3, and both new faces turned by less than 60 degrees from the old ones.
TriangleSoup irregular(const TriangleSoup& soup, double fraction, std::uint64_t seed);

//! The face count of icosphere(frequency) closest to `faces`.
int icosphere_frequency(std::size_t faces);

//! The benchmarks' standard input: icosphere of about `faces` faces with 3% of its edges tried for a
//! flip, which leaves about 1% valence-3/4 and 2% high-valence vertices (the paper's models have a few
//! percent of each), so that every conversion phase has work and 1-to-9 subdivision runs.
TriangleSoup irregular_sphere(std::size_t faces);

//! A closed CGAL mesh from MESH567_BENCH_MESH_DIR (e.g. "bunny00"); empty when it is missing.
TriangleSoup cgal_mesh(const std::string& name);

}  // namespace mesh567::bench
