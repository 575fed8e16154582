#pragma once
//! A tip's reach (ALGORITHM.md 5.5.2), worked out for the tests from the normative formulas rather than
//! taken from the implementations' length_targets and within_tip_reach.

#include <cstddef>

#include "core/triangle_soup.hpp"

namespace mesh567::verify {

//! 5.5.0's target edge L for enhancement over `input` of a mesh with `faces` live faces at its start: A the
//! sum, in the soup's face order, of half the norm of each face's area vector (canonical corners), L the
//! edge of an equilateral triangle of area A / faces. A tip's reach is 0.25 L.
double target_edge_by_the_formula(const TriangleSoup& input, std::size_t faces);

//! Whether p is within the reach of tip v of `input` for enhancement of a mesh with `faces` live faces at
//! its start. The implementations compare squared_norm(x - P_S(v)) <= (0.25 L)^2 in doubles, each side
//! within a few units in the last place of its exact value (L as above, to the bit), so the distance may
//! exceed the reach by a relative 1e-15; 1e-12 covers that with a wide margin and is far below any change
//! of the reach itself.
bool within_reach_of_tip(const Vec3& p, const TriangleSoup& input, VertexIndex v, std::size_t faces);

}  // namespace mesh567::verify
