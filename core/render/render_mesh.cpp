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
  Image image = rasterise(soup, colours_for(soup, options), options.render);
  if (options.colours == ColourScheme::valence && options.legend) {
    std::vector<LegendEntry> entries;
    for (const ValenceClass& c : kValenceClasses) entries.push_back({c.colour, c.label});
    draw_legend(image, entries);
  }
  return image;
}

}  // namespace mesh567::render
