#pragma once
//! A legend drawn into a picture: a swatch and a short label per entry, top-left, on a white panel.

#include <string>
#include <vector>

#include "core/render/image.hpp"

namespace mesh567::render {

struct LegendEntry {
  Rgb colour;
  //! Digits, '<', '>', '=', '-' and spaces (the built-in font has no other glyphs; others draw blank).
  std::string label;
};

//! The font's pixel size for a picture: 2×2 blocks from 400 pixels on the smaller side, else single pixels.
int legend_scale(int width, int height);

//! The width in pixels of the legend panel draw_legend draws (0 for no entries).
int legend_width(const std::vector<LegendEntry>& entries, int scale);

//! Draws the entries one above the other in the image's top-left corner, clipped to the image.
void draw_legend(Image& image, const std::vector<LegendEntry>& entries);

}  // namespace mesh567::render
