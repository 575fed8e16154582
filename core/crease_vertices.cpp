#include "core/crease_vertices.hpp"

#include <algorithm>
#include <utility>

#include "core/canonical_triangle.hpp"
#include "core/feature_vertices.hpp"
#include "core/numeric/face_geometry.hpp"

namespace mesh567 {

std::vector<std::optional<CreaseEnds>> crease_vertices(const TriangleSoup& input_surface, double rigidity) {
  return crease_vertices(input_surface, rigidity, feature_vertices(input_surface, rigidity));
}

std::vector<std::optional<CreaseEnds>> crease_vertices(const TriangleSoup& input_surface, double rigidity,
                                                       const std::vector<bool>& features) {
  return crease_analysis(input_surface, rigidity, features).creases;
}

CreaseAnalysis crease_analysis(const TriangleSoup& input_surface, double rigidity, const std::vector<bool>& features) {
  // Both ends of a crease edge are feature vertices, so only the sides between two of them are paired up
  // (on a smooth scan, none). Each face's unit normal under both of its half-edges' undirected keys: after
  // sorting, the two faces of an edge are adjacent entries.
  struct Side {
    VertexIndex a;
    VertexIndex b;
    Vec3 normal;
  };
  std::vector<Side> sides;
  for (const Triangle& face : input_surface.triangles) {
    const Triangle t = canonical(face);
    if (!features[t[0]] && !features[t[1]] && !features[t[2]]) continue;
    const Vec3 n = numeric::unit_normal(input_surface.positions[t[0]], input_surface.positions[t[1]],
                                        input_surface.positions[t[2]]);
    for (std::size_t k = 0; k < 3; ++k) {
      const VertexIndex u = t[k], w = t[(k + 1) % 3];
      // In a closed manifold the other face of the side has the same two ends, so it is kept too.
      if (features[u] && features[w]) sides.push_back({std::min(u, w), std::max(u, w), n});
    }
  }
  std::sort(sides.begin(), sides.end(),
            [](const Side& l, const Side& r) { return std::pair(l.a, l.b) < std::pair(r.a, r.b); });
  std::vector<std::vector<VertexIndex>> ends(input_surface.positions.size());
  for (std::size_t i = 0; i + 1 < sides.size(); i += 2) {
    const Side& first = sides[i];
    const Side& second = sides[i + 1];
    if (!(dot(first.normal, second.normal) < rigidity)) continue;
    ends[first.a].push_back(first.b);
    ends[first.b].push_back(first.a);
  }
  CreaseAnalysis analysis{std::vector<std::optional<CreaseEnds>>(ends.size()), std::vector<bool>(ends.size(), false)};
  for (std::size_t v = 0; v < ends.size(); ++v) {
    if (ends[v].size() == 2) {
      analysis.creases[v] = CreaseEnds{std::min(ends[v][0], ends[v][1]), std::max(ends[v][0], ends[v][1])};
    }
    analysis.tips[v] = v < features.size() && features[v] && ends[v].size() < 2;
  }
  return analysis;
}

}  // namespace mesh567
