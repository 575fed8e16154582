#include "core/feature_vertices.hpp"

#include "core/canonical_triangle.hpp"
#include "core/numeric/face_geometry.hpp"

namespace mesh567 {

std::vector<bool> feature_vertices(const TriangleSoup& input_surface, double rigidity) {
  // Each vertex's face normals in one array (in the soup's face order), not a vector per vertex: a
  // million small allocations were a tenth of the analysis of a million-face input.
  const std::size_t vertex_count = input_surface.positions.size();
  std::vector<std::size_t> start(vertex_count + 1, 0);
  for (const Triangle& face : input_surface.triangles) {
    for (const VertexIndex v : face) ++start[v + 1];
  }
  for (std::size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<Vec3> normals(start[vertex_count]);
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (const Triangle& face : input_surface.triangles) {
    // Canonical corners so that the normal's bits do not depend on which corner the file listed first.
    const Triangle t = canonical(face);
    const Vec3 n = numeric::unit_normal(input_surface.positions[t[0]], input_surface.positions[t[1]],
                                        input_surface.positions[t[2]]);
    for (const VertexIndex v : t) normals[next[v]++] = n;
  }
  std::vector<bool> feature(vertex_count, false);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    for (std::size_t i = start[v]; i < start[v + 1] && !feature[v]; ++i) {
      for (std::size_t j = i + 1; j < start[v + 1] && !feature[v]; ++j) {
        feature[v] = dot(normals[i], normals[j]) < rigidity;
      }
    }
  }
  return feature;
}

}  // namespace mesh567
