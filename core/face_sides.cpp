#include "core/face_sides.hpp"

#include <algorithm>
#include <tuple>

namespace mesh567 {

bool well_formed(const Triangle& t, std::size_t vertex_count) {
  return t[0] < vertex_count && t[1] < vertex_count && t[2] < vertex_count && t[0] != t[1] && t[1] != t[2] &&
         t[2] != t[0];
}

std::vector<FaceSide> sorted_face_sides(const TriangleSoup& soup) {
  std::vector<FaceSide> sides;
  sides.reserve(3 * soup.triangles.size());
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    if (!well_formed(t, soup.positions.size())) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      const VertexIndex from = t[c];
      const VertexIndex to = t[(c + 1) % 3];
      sides.push_back({std::min(from, to), std::max(from, to), static_cast<std::uint32_t>(f), from < to});
    }
  }
  std::sort(sides.begin(), sides.end(), [](const FaceSide& a, const FaceSide& b) {
    return std::tie(a.low, a.high, a.face) < std::tie(b.low, b.high, b.face);
  });
  return sides;
}

}  // namespace mesh567
