#pragma once
//! Feature vertices of an input surface: the vertices decimation pins and geometry enhancement holds fixed
//! or, on a single crease, lets slide along it (ALGORITHM.md §5.2). Shared by both implementations and
//! the `features` command.

#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567 {

//! One flag per input vertex: true when two of its incident faces (any two, not only neighbours) have
//! unit normals (core/numeric/face_geometry.hpp, corners in canonical order) whose dot product is below
//! `rigidity`. A degenerate incident face has the zero normal, so its dot products are 0.
//! Precondition: every index is in range. O(sum of valence²).
std::vector<bool> feature_vertices(const TriangleSoup& input_surface, double rigidity);

}  // namespace mesh567
