#include "core/render/render_mesh.hpp"

#include <vector>

#include "core/render/legend.hpp"
#include "core/render/surface_colouring.hpp"

namespace mesh567::render {
namespace {

SurfaceColours colours_for(const TriangleSoup& soup, const PictureOptions& options) {
  switch (options.colours) {
    case ColourScheme::valence:
      return valence_colours(soup);
    case ColourScheme::features:
      return feature_colours(soup, options.rigidity);
    case ColourScheme::quality:
      return quality_colours(soup);
    case ColourScheme::none:
      break;
  }
  return plain_colours(soup);
}

}  // namespace

Image render_mesh(const TriangleSoup& soup, const PictureOptions& options) {
  std::vector<LegendEntry> legend;
  if (options.colours == ColourScheme::valence && options.legend) {
    for (const ValenceClass& c : kValenceClasses) legend.push_back({c.colour, c.label});
  }
  // The mesh is framed beside the legend, never under it.
  RenderOptions render = options.render;
  const int width = legend_width(legend, legend_scale(render.width, render.height));
  if (width < render.width / 3) render.inset_left = width;
  Image image = rasterise(soup, colours_for(soup, options), render);
  draw_legend(image, legend);
  return image;
}

}  // namespace mesh567::render
