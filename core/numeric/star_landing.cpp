#include "core/numeric/star_landing.hpp"

#include <limits>

#include "core/numeric/closest_point.hpp"

namespace mesh567::numeric {

StarLanding land_on_star(const SurfaceStars& stars, const Vec3& q, VertexIndex j) {
  const std::vector<Vec3>& p = stars.positions();
  StarLanding best{Vec3{}, std::numeric_limits<double>::infinity(), j};
  const Triangle* landed = nullptr;
  for (const Triangle& t : stars.triangles(j)) {
    const Vec3 point = closest_point_on_triangle(q, p[t[0]], p[t[1]], p[t[2]]);
    const double distance2 = squared_norm(q - point);
    if (distance2 < best.distance2) {
      best.point = point;
      best.distance2 = distance2;
      landed = &t;
    }
  }
  if (landed == nullptr) return best;
  double corner_distance2 = std::numeric_limits<double>::infinity();
  for (const VertexIndex k : *landed) {
    const double d2 = squared_norm(p[k] - best.point);
    if (d2 < corner_distance2 || (d2 == corner_distance2 && k < best.corner)) {
      best.corner = k;
      corner_distance2 = d2;
    }
  }
  return best;
}

}  // namespace mesh567::numeric
