#include "core/render/legend.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>

namespace mesh567::render {
namespace {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr int kLargeFrom = 400;
constexpr Rgb kInk{30, 30, 30};
constexpr Rgb kPanel{255, 255, 255};
constexpr Rgb kFrame{120, 120, 120};

struct Glyph {
  char symbol;
  std::array<std::string_view, kGlyphHeight> rows;
};

constexpr std::array<Glyph, 14> kFont{{
    {'0', {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."}},
    {'1', {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."}},
    {'2', {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"}},
    {'3', {"####.", "....#", "....#", ".###.", "....#", "....#", "####."}},
    {'4', {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."}},
    {'5', {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."}},
    {'6', {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."}},
    {'7', {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."}},
    {'8', {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."}},
    {'9', {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."}},
    {'<', {"...#.", "..#..", ".#...", "#....", ".#...", "..#..", "...#."}},
    {'>', {".#...", "..#..", "...#.", "....#", "...#.", "..#..", ".#..."}},
    {'=', {".....", ".....", "#####", ".....", "#####", ".....", "....."}},
    {'-', {".....", ".....", ".....", "#####", ".....", ".....", "....."}},
}};

void fill(Image& image, int x0, int y0, int w, int h, Rgb colour) {
  for (int y = std::max(0, y0); y < std::min(image.height, y0 + h); ++y) {
    for (int x = std::max(0, x0); x < std::min(image.width, x0 + w); ++x) image.set(x, y, colour);
  }
}

void draw_text(Image& image, int x0, int y0, std::string_view text, int pixel) {
  for (const char symbol : text) {
    const auto glyph =
        std::find_if(kFont.begin(), kFont.end(), [symbol](const Glyph& g) { return g.symbol == symbol; });
    if (glyph != kFont.end()) {
      for (int r = 0; r < kGlyphHeight; ++r) {
        for (int c = 0; c < kGlyphWidth; ++c) {
          if (glyph->rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] == '#') {
            fill(image, x0 + c * pixel, y0 + r * pixel, pixel, pixel, kInk);
          }
        }
      }
    }
    x0 += (kGlyphWidth + 1) * pixel;
  }
}

}  // namespace

int legend_scale(int width, int height) { return std::min(width, height) >= kLargeFrom ? 2 : 1; }

int legend_width(const std::vector<LegendEntry>& entries, int scale) {
  if (entries.empty()) return 0;
  std::size_t longest = 0;
  for (const LegendEntry& e : entries) longest = std::max(longest, e.label.size());
  const int pad = 3 * scale;
  return pad + kGlyphHeight * scale + pad + static_cast<int>(longest) * (kGlyphWidth + 1) * scale + pad;
}

void draw_legend(Image& image, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  const int scale = legend_scale(image.width, image.height);
  const int pad = 3 * scale;
  const int swatch = kGlyphHeight * scale;
  const int row = swatch + pad;
  const int width = legend_width(entries, scale);
  const int height = pad + static_cast<int>(entries.size()) * row;
  fill(image, 0, 0, width + 1, height + 1, kFrame);
  fill(image, 0, 0, width, height, kPanel);
  int y = pad;
  for (const LegendEntry& e : entries) {
    fill(image, pad, y, swatch, swatch, e.colour);
    draw_text(image, pad + swatch + pad, y, e.label, scale);
    y += row;
  }
}

}  // namespace mesh567::render
