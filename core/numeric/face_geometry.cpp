#include "core/numeric/face_geometry.hpp"

#include <algorithm>
#include <cmath>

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

namespace {

double corner_cosine(const Vec3& corner, const Vec3& next, const Vec3& previous) {
  const Vec3 u = next - corner;
  const Vec3 v = previous - corner;
  return dot(u, v) / std::sqrt(dot(u, u) * dot(v, v));
}

}  // namespace

double largest_cosine(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  // A non-degenerate face has no zero-length edge, so no cosine divides by zero.
  if (is_degenerate(p0, p1, p2)) return 1.0;
  return std::max(std::max(corner_cosine(p0, p1, p2), corner_cosine(p1, p2, p0)), corner_cosine(p2, p0, p1));
}

}  // namespace mesh567::numeric
