#pragma once
//! A closed box with a CAD fan on a crease, for high-valence removal's arc start (ALGORITHM.md §3.5):
//! the top side is one fan of thin triangles from a vertex P in the middle of its front edge to the
//! many vertices of its back edge, the bottom side the same fan from Q below P. P and Q are pivots with
//! two crease spokes each and narrow sectors on one side of the crease, as in turbine's fans.

#include <rapidcheck.h>

#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::verify {

//! The box [0, xs.back()] × [0, 1] × [0, 1]; the back edges (y = 1) carry the vertices x in xs (strictly
//! ascending from 0, at least two), the front edges only 0, `fan_x` (strictly inside) and xs.back().
//! Faces facing out.
TriangleSoup fanned_box(const std::vector<double>& xs, double fan_x);

//! fanned_box with 4..31 back vertices 0.05..1 apart and the fan's apex anywhere inside the front edge,
//! vertex and face order shuffled.
rc::Gen<TriangleSoup> fanned_box();

}  // namespace mesh567::verify
