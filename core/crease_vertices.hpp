#pragma once
//! Crease vertices and tips of an input surface (ALGORITHM.md §5.2): the feature vertices that lie on
//! exactly one sharp crease line and may slide along it during geometry enhancement, and those on no line
//! through them (a cone's apex, a crease line's end), which enhancement moves within a reach of where they
//! are; the other feature vertices, corners of three or more crease lines, are held fixed.

#include <array>
#include <optional>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567 {

//! The two input vertices a crease vertex's crease edges lead to, ascending: its slide domain is the
//! input segments from the vertex to each of them.
using CreaseEnds = std::array<VertexIndex, 2>;

//! One entry per input vertex each. An edge is a crease edge when the unit normals
//! (core/numeric/face_geometry.hpp, corners in canonical order) of its two faces have a dot product below
//! the feature threshold, so both its ends are feature vertices (core/feature_vertices.hpp).
struct CreaseAnalysis {
  //! The crease ends of a vertex with exactly two incident crease edges, none otherwise.
  std::vector<std::optional<CreaseEnds>> creases;
  //! Whether the vertex is a tip: a feature vertex with fewer than two incident crease edges.
  std::vector<bool> tips;
};

//! The crease analysis of `input_surface` at `rigidity`, for a caller that has `features` =
//! feature_vertices(input_surface, rigidity) at hand. Precondition: a closed, oriented manifold (every edge
//! has exactly two faces, validate()), indices in range. O(F log F).
CreaseAnalysis crease_analysis(const TriangleSoup& input_surface, double rigidity, const std::vector<bool>& features);

//! crease_analysis(input_surface, rigidity, feature_vertices(input_surface, rigidity)).creases.
std::vector<std::optional<CreaseEnds>> crease_vertices(const TriangleSoup& input_surface, double rigidity);

//! crease_analysis(input_surface, rigidity, features).creases.
std::vector<std::optional<CreaseEnds>> crease_vertices(const TriangleSoup& input_surface, double rigidity,
                                                       const std::vector<bool>& features);

}  // namespace mesh567
