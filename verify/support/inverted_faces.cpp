#include "verify/support/inverted_faces.hpp"

#include <array>
#include <limits>

#include "core/canonical_triangle.hpp"
#include "core/numeric/closest_point.hpp"

namespace mesh567::verify {
namespace {

std::array<Vec3, 3> corners(const TriangleSoup& soup, const Triangle& t) {
  const Triangle c = canonical(t);
  return {soup.positions[c[0]], soup.positions[c[1]], soup.positions[c[2]]};
}

}  // namespace

std::size_t inverted_faces_by_brute_force(const TriangleSoup& mesh, const TriangleSoup& surface) {
  std::size_t inverted = 0;
  for (const Triangle& t : mesh.triangles) {
    const std::array<Vec3, 3> p = corners(mesh, t);
    const Vec3 g = (p[0] + p[1] + p[2]) / 3.0;
    double best = std::numeric_limits<double>::infinity();
    Triangle best_key{};
    std::array<Vec3, 3> nearest{};
    for (const Triangle& s : surface.triangles) {
      const std::array<Vec3, 3> r = corners(surface, s);
      const double d2 = squared_norm(g - numeric::closest_point_on_triangle(g, r[0], r[1], r[2]));
      // Strictly smaller keys only: the earlier of two equal triangles wins.
      if (d2 < best || (d2 == best && sorted(s) < best_key)) {
        best = d2;
        best_key = sorted(s);
        nearest = r;
      }
    }
    const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
    if (dot(n, cross(nearest[1] - nearest[0], nearest[2] - nearest[0])) < 0.0) ++inverted;
  }
  return inverted;
}

}  // namespace mesh567::verify
