#include "core/feature_vertices.hpp"

#include "core/canonical_triangle.hpp"
#include "core/numeric/face_geometry.hpp"

namespace mesh567 {

std::vector<bool> feature_vertices(const TriangleSoup& input_surface, double rigidity) {
  std::vector<std::vector<Vec3>> normals(input_surface.positions.size());
  for (const Triangle& face : input_surface.triangles) {
    // Canonical corners so that the normal's bits do not depend on which corner the file listed first.
    const Triangle t = canonical(face);
    const Vec3 n = numeric::unit_normal(input_surface.positions[t[0]], input_surface.positions[t[1]],
                                        input_surface.positions[t[2]]);
    for (const VertexIndex v : t) normals[v].push_back(n);
  }
  std::vector<bool> feature(input_surface.positions.size(), false);
  for (std::size_t v = 0; v < normals.size(); ++v) {
    const std::vector<Vec3>& n = normals[v];
    for (std::size_t i = 0; i < n.size() && !feature[v]; ++i) {
      for (std::size_t j = i + 1; j < n.size() && !feature[v]; ++j) feature[v] = dot(n[i], n[j]) < rigidity;
    }
  }
  return feature;
}

}  // namespace mesh567
