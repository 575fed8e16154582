#include "core/numeric/face_geometry.hpp"

#include <algorithm>

namespace mesh567::numeric {

Vec3 area_vector(const Vec3& p0, const Vec3& p1, const Vec3& p2) { return cross(p1 - p0, p2 - p0); }

Vec3 unit_normal(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const Vec3 n = area_vector(p0, p1, p2);
  const double length = norm(n);
  if (length == 0.0) return {};
  return n / length;
}

bool is_degenerate(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const double nn = squared_norm(area_vector(p0, p1, p2));
  const double l = std::max({squared_norm(p1 - p0), squared_norm(p2 - p1), squared_norm(p0 - p2)});
  return nn <= kDegenerateSine * kDegenerateSine * l * l;
}

}  // namespace mesh567::numeric
