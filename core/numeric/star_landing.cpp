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
  if (landed != nullptr) best.corner = nearest_corner_of(*landed, best.point, p);
  return best;
}

VertexIndex nearest_corner_of(const Triangle& t, const Vec3& point, const std::vector<Vec3>& p) {
  VertexIndex corner = t[0];
  double best = squared_norm(p[t[0]] - point);
  for (std::size_t k = 1; k < 3; ++k) {
    const double d2 = squared_norm(p[t[k]] - point);
    if (d2 < best || (d2 == best && t[k] < corner)) {
      corner = t[k];
      best = d2;
    }
  }
  return corner;
}

}  // namespace mesh567::numeric
