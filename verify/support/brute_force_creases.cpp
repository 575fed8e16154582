#include "verify/support/brute_force_creases.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "core/numeric/face_geometry.hpp"

namespace mesh567::verify {

BruteForceCreases brute_force_creases(const TriangleSoup& soup, double rigidity) {
  const std::size_t n = soup.positions.size();
  std::vector<std::vector<Vec3>> normals_at(n);
  std::map<std::pair<VertexIndex, VertexIndex>, std::vector<Vec3>> sides;
  for (Triangle t : soup.triangles) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    const Vec3 normal = numeric::unit_normal(soup.positions[t[0]], soup.positions[t[1]], soup.positions[t[2]]);
    for (std::size_t k = 0; k < 3; ++k) {
      normals_at[t[k]].push_back(normal);
      sides[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}].push_back(normal);
    }
  }
  BruteForceCreases out{std::vector<bool>(n, false), std::vector<std::set<VertexIndex>>(n)};
  for (std::size_t v = 0; v < n; ++v) {
    const std::vector<Vec3>& normals = normals_at[v];
    for (std::size_t a = 0; a < normals.size() && !out.features[v]; ++a) {
      for (std::size_t b = a + 1; b < normals.size(); ++b) {
        if (dot(normals[a], normals[b]) < rigidity) {
          out.features[v] = true;
          break;
        }
      }
    }
  }
  for (const auto& [edge, normals] : sides) {
    if (normals.size() == 2 && dot(normals[0], normals[1]) < rigidity) {
      out.crease_neighbours[edge.first].insert(edge.second);
      out.crease_neighbours[edge.second].insert(edge.first);
    }
  }
  return out;
}

std::vector<std::optional<CreaseEnds>> BruteForceCreases::creases() const {
  std::vector<std::optional<CreaseEnds>> out(features.size());
  for (VertexIndex v = 0; v < out.size(); ++v) {
    if (crease(v)) out[v] = CreaseEnds{*crease_neighbours[v].begin(), *crease_neighbours[v].rbegin()};
  }
  return out;
}

std::vector<bool> BruteForceCreases::tips() const {
  std::vector<bool> out(features.size());
  for (VertexIndex v = 0; v < out.size(); ++v) out[v] = tip(v);
  return out;
}

LengthRole BruteForceCreases::length_role(VertexIndex v) const {
  if (crease(v)) return LengthRole::kCrease;
  return corner(v) ? LengthRole::kFixed : LengthRole::kFree;
}

}  // namespace mesh567::verify
