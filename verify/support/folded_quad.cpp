#include "verify/support/folded_quad.hpp"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/generate/closed_meshes.hpp"
#include "core/vertex_valences.hpp"

namespace mesh567::verify {
namespace {

// The index of the face with directed edge u -> v, if any.
std::optional<std::size_t> face_with(const TriangleSoup& soup, VertexIndex u, VertexIndex v) {
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    for (std::size_t k = 0; k < 3; ++k) {
      if (t[k] == u && t[(k + 1) % 3] == v) return f;
    }
  }
  return std::nullopt;
}

VertexIndex third(const Triangle& t, VertexIndex u, VertexIndex v) {
  for (const VertexIndex w : t) {
    if (w != u && w != v) return w;
  }
  throw std::logic_error("folded_quad: face without a third corner");
}

}  // namespace

FoldedQuad folded_quad() {
  FoldedQuad result{generate::ellipsoid(8), {}};
  TriangleSoup& input = result.input;
  const std::vector<int> valence = vertex_valences(input);
  for (const Triangle& t : input.triangles) {
    const VertexIndex a = t[0], b = t[1];
    const std::size_t f1 = *face_with(input, a, b);
    const std::size_t f2 = *face_with(input, b, a);
    const VertexIndex c = third(input.triangles[f1], a, b), d = third(input.triangles[f2], a, b);
    if (std::max({valence[a], valence[b], valence[c], valence[d]}) != 6 ||
        std::min({valence[a], valence[b], valence[c], valence[d]}) != 6) {
      continue;
    }
    input.positions[a] = input.positions[a] + 0.6 * (input.positions[b] - input.positions[a]);
    result.mesh = input;
    result.mesh.triangles[f1] = {d, b, c};
    result.mesh.triangles[f2] = {c, a, d};
    return result;
  }
  throw std::logic_error("folded_quad: no edge with four valence-6 vertices");
}

}  // namespace mesh567::verify
