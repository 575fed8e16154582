#pragma once
//! Crease vertices of an input surface (ALGORITHM.md §5.2): the feature vertices that lie on exactly one
//! sharp crease line and may slide along it during geometry enhancement, instead of being held fixed.

#include <array>
#include <optional>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567 {

//! The two input vertices a crease vertex's crease edges lead to, ascending: its slide domain is the
//! input segments from the vertex to each of them.
using CreaseEnds = std::array<VertexIndex, 2>;

//! One entry per input vertex: its crease ends when it has exactly two incident crease edges, none
//! otherwise. An edge is a crease edge when the unit normals (core/numeric/face_geometry.hpp, corners in
//! canonical order) of its two faces have a dot product below `rigidity`, so both its ends are feature
//! vertices (core/feature_vertices.hpp). Precondition: a closed, oriented manifold (every edge has
//! exactly two faces, validate()), indices in range. O(F log F).
std::vector<std::optional<CreaseEnds>> crease_vertices(const TriangleSoup& input_surface, double rigidity);

//! The same for a caller that has `features` = feature_vertices(input_surface, rigidity) at hand: both
//! ends of a crease edge are feature vertices, so only the sides between two of them are paired up (on a
//! smooth scan, none).
std::vector<std::optional<CreaseEnds>> crease_vertices(const TriangleSoup& input_surface, double rigidity,
                                                       const std::vector<bool>& features);

}  // namespace mesh567
