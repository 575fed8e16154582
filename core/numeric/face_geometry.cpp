#include "core/numeric/face_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace mesh567::numeric {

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
