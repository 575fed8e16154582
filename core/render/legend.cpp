#include "core/render/legend.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>

namespace mesh567::render {
namespace {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr int kPixel = 2;  // each font pixel is a 2×2 block, readable on a small picture
constexpr int kRow = kGlyphHeight * kPixel + 6;
constexpr int kPad = 6;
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

void draw_text(Image& image, int x0, int y0, std::string_view text) {
  for (const char symbol : text) {
    const auto glyph =
        std::find_if(kFont.begin(), kFont.end(), [symbol](const Glyph& g) { return g.symbol == symbol; });
    if (glyph != kFont.end()) {
      for (int r = 0; r < kGlyphHeight; ++r) {
        for (int c = 0; c < kGlyphWidth; ++c) {
          if (glyph->rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] == '#') {
            fill(image, x0 + c * kPixel, y0 + r * kPixel, kPixel, kPixel, kInk);
          }
        }
      }
    }
    x0 += (kGlyphWidth + 1) * kPixel;
  }
}

}  // namespace

void draw_legend(Image& image, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  std::size_t longest = 0;
  for (const LegendEntry& e : entries) longest = std::max(longest, e.label.size());
  const int swatch = kGlyphHeight * kPixel;
  const int width = kPad + swatch + kPad + static_cast<int>(longest) * (kGlyphWidth + 1) * kPixel + kPad;
  const int height = kPad + static_cast<int>(entries.size()) * kRow - 6 + kPad;
  fill(image, 0, 0, width + 1, height + 1, kFrame);
  fill(image, 0, 0, width, height, kPanel);
  int y = kPad;
  for (const LegendEntry& e : entries) {
    fill(image, kPad, y, swatch, swatch, e.colour);
    draw_text(image, kPad + swatch + kPad, y, e.label);
    y += kRow;
  }
}

}  // namespace mesh567::render
