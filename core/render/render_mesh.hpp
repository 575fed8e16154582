#pragma once
//! A picture of a mesh in one call: colouring, rasterising and, for valence colours, the legend.

#include "core/render/image.hpp"
#include "core/render/rasterise.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567::render {

enum class ColourScheme { valence, features, quality, none };

struct PictureOptions {
  RenderOptions render;
  ColourScheme colours = ColourScheme::valence;
  //! For ColourScheme::features: the threshold of core/feature_vertices.hpp.
  double rigidity = 0.15;
  //! For ColourScheme::valence: draw the classes' colours and labels in the top-left corner.
  bool legend = true;
};

//! The mesh coloured as asked and rasterised; the valence legend drawn over it. Precondition: indices in
//! range and positions finite (what read_mesh returns). Throws std::invalid_argument as rasterise.
Image render_mesh(const TriangleSoup& soup, const PictureOptions& options);

}  // namespace mesh567::render
