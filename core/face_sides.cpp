#include "core/face_sides.hpp"

#include <algorithm>
#include <cstddef>
#include <tuple>

namespace mesh567 {

bool well_formed(const Triangle& t, std::size_t vertex_count) {
  return t[0] < vertex_count && t[1] < vertex_count && t[2] < vertex_count && t[0] != t[1] && t[1] != t[2] &&
         t[2] != t[0];
}

std::vector<FaceSide> sorted_face_sides(const TriangleSoup& soup) {
  // A counting sort by the smaller endpoint, then each endpoint's few sides by (high, face): a comparison
  // sort of all 3F sides was most of the time a million-face input spends in validation. The order is
  // the same, as no two sides share (low, high, face).
  const std::size_t vertex_count = soup.positions.size();
  std::vector<std::size_t> start(vertex_count + 1, 0);
  for (const Triangle& t : soup.triangles) {
    if (!well_formed(t, vertex_count)) continue;
    for (std::size_t c = 0; c < 3; ++c) ++start[std::min(t[c], t[(c + 1) % 3]) + 1];
  }
  for (std::size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<FaceSide> sides(start[vertex_count]);
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    if (!well_formed(t, vertex_count)) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      const VertexIndex from = t[c];
      const VertexIndex to = t[(c + 1) % 3];
      sides[next[std::min(from, to)]++] = {std::min(from, to), std::max(from, to), static_cast<std::uint32_t>(f),
                                           from < to};
    }
  }
  const auto by_high_then_face = [](const FaceSide& a, const FaceSide& b) {
    return std::tie(a.high, a.face) < std::tie(b.high, b.face);
  };
  for (std::size_t v = 0; v < vertex_count; ++v) {
    std::sort(sides.begin() + static_cast<std::ptrdiff_t>(start[v]),
              sides.begin() + static_cast<std::ptrdiff_t>(start[v + 1]), by_high_then_face);
  }
  return sides;
}

}  // namespace mesh567
