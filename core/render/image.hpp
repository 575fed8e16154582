#pragma once
//! An 8-bit RGB raster, rows top to bottom, the renderer's output and the PNG writer's input.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::render {

struct Image {
  int width = 0;
  int height = 0;
  //! width·height·3 bytes, row by row from the top, red, green, blue.
  std::vector<std::uint8_t> rgb;

  Image() = default;
  Image(int w, int h, Rgb fill)
      : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3) {
    for (std::size_t i = 0; i < rgb.size(); i += 3) {
      rgb[i] = fill.r;
      rgb[i + 1] = fill.g;
      rgb[i + 2] = fill.b;
    }
  }

  //! Precondition: 0 ≤ x < width, 0 ≤ y < height.
  Rgb at(int x, int y) const {
    const std::size_t i = offset(x, y);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
  void set(int x, int y, Rgb c) {
    const std::size_t i = offset(x, y);
    rgb[i] = c.r;
    rgb[i + 1] = c.g;
    rgb[i + 2] = c.b;
  }

 private:
  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  }
};

}  // namespace mesh567::render
