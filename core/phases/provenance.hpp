#pragma once
//! The exact rules by which low-valence removal places a new vertex (ALGORITHM.md §1.4, §1.5), written
//! once for both implementations: they need no mesh, only the provenance of the vertices created so far.

#include <array>
#include <vector>

#include "core/exact_rational.hpp"
#include "core/phases/low_valence.hpp"
#include "core/vec3.hpp"

namespace mesh567 {

//! The provenance of a pattern point with barycentric coordinates `bary` over the sector corners
//! `corners` (v, x_s, x_{s+1}), in the sector face hosted by input face `host` (ascending indices): host
//! H and the sum over the corners of bary[c] times the corner's weights over H (an input vertex weighs 1
//! in its own slot; vertex input_vertices + i has the weights of earlier[i]). Throws std::logic_error
//! when a weight falls on a vertex that is not a corner of H, or on a Rational overflow.
Provenance compose_provenance(const std::array<VertexIndex, 3>& host, const std::array<Rational, 3>& bary,
                              const std::array<VertexIndex, 3>& corners, VertexIndex input_vertices,
                              const std::vector<Provenance>& earlier);

//! §1.5: double(w_0) * P[h_0] + double(w_1) * P[h_1] + double(w_2) * P[h_2] per component, left to
//! right, for the host's input positions p0, p1, p2.
Vec3 provenance_position(const Provenance& provenance, const Vec3& p0, const Vec3& p1, const Vec3& p2);

}  // namespace mesh567
