#pragma once
//! What a picture's colours say: each vertex's valence class, the feature vertices enhancement holds, or
//! each face's smallest angle.

#include <array>
#include <string>

#include "core/render/rasterise.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567::render {

//! A valence class as the pictures show it: its label in the legend and its colour.
struct ValenceClass {
  const char* label;
  Rgb colour;
};

//! Valence ≤ 4 magenta, 5 blue, 6 light grey, 7 orange, ≥ 8 red (the 5-6-7 classes are the quiet ones, what
//! the conversion removes stands out).
inline constexpr std::array<ValenceClass, 5> kValenceClasses{{{"<=4", {200, 60, 200}},
                                                              {"5", {50, 105, 230}},
                                                              {"6", {215, 215, 215}},
                                                              {"7", {245, 150, 30}},
                                                              {">=8", {215, 30, 30}}}};

//! Index into kValenceClasses of a valence: 0 for ≤ 4 … 4 for ≥ 8.
constexpr std::size_t valence_class(int valence) {
  return valence <= 4 ? 0 : valence >= 8 ? 4 : static_cast<std::size_t>(valence - 4);
}

//! Each vertex in the colour of its valence class (valence: distinct neighbours along face edges).
//! Precondition: indices in range. O(F log F).
SurfaceColours valence_colours(const TriangleSoup& soup);

//! Feature vertices (core/feature_vertices.hpp at this rigidity) that enhancement holds fixed in red,
//! those that slide along their crease (core/crease_vertices.hpp) in orange, the tips it moves within their
//! reach in yellow, the others light grey.
SurfaceColours feature_colours(const TriangleSoup& soup, double rigidity);

//! Each face by its smallest angle: red at 0°, yellow at 30°, green at 60° (equilateral), linearly between.
SurfaceColours quality_colours(const TriangleSoup& soup);

//! Every face in one light grey.
SurfaceColours plain_colours(const TriangleSoup& soup);

}  // namespace mesh567::render
