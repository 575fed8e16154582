#pragma once
//! Closed meshes with sharp creases for the tests of crease vertices (ALGORITHM.md §5.2): the surface of
//! an axis-aligned box whose six sides are grids over given coordinates, so every vertex inside a box
//! edge has exactly two crease edges (along that edge) and every box corner three.

#include <rapidcheck.h>

#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::verify {

//! The box [xs.front(), xs.back()] × [ys.front(), ys.back()] × [zs.front(), zs.back()], each side a grid
//! of the coordinates in xs, ys, zs (strictly ascending, at least two each), every grid cell split into
//! two triangles, faces facing out. Vertices in ascending (x, y, z) index order.
TriangleSoup sharp_box(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<double>& zs);

//! sharp_box over 2..6 random coordinates per axis, unequally spaced (gaps 0.2..2), vertex and face order
//! shuffled.
rc::Gen<TriangleSoup> sharp_box();

//! A long thin sharp_box whose four long box edges are crowded with crease vertices: 4..11 x coordinates
//! 0.05..0.3 apart, 2..3 y and z coordinates 0.25..2 apart, so that after decimation the crease edges
//! along x are short against the length pass's target (ALGORITHM.md 5.5.0) and its crease collapses get
//! their chance. Vertex and face order shuffled.
rc::Gen<TriangleSoup> crowded_crease_box();

}  // namespace mesh567::verify
