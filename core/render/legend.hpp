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

//! Draws the entries one above the other in the image's top-left corner, clipped to the image.
void draw_legend(Image& image, const std::vector<LegendEntry>& entries);

}  // namespace mesh567::render
