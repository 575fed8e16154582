#include "core/numeric/surface_normals.hpp"

#include "core/numeric/face_geometry.hpp"

namespace mesh567::numeric {

std::vector<Vec3> vertex_normals(const SurfaceStars& stars) {
  const std::vector<Vec3>& p = stars.positions();
  std::vector<Vec3> normals(p.size());
  for (std::size_t j = 0; j < p.size(); ++j) {
    Vec3 sum{};
    for (const Triangle& t : stars.triangles(static_cast<VertexIndex>(j))) {
      sum = sum + area_vector(p[t[0]], p[t[1]], p[t[2]]);
    }
    const double length = norm(sum);
    if (length > 0.0) normals[j] = sum / length;
  }
  return normals;
}

bool faces_along(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& direction) {
  return dot(area_vector(p0, p1, p2), direction) > 0.0;
}

}  // namespace mesh567::numeric
