#include "core/numeric/face_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace mesh567::numeric {

double largest_cosine(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  // The guards evaluate this for every face around every candidate, so each difference and squared
  // length is computed once and shared between is_degenerate's terms and the corners that use it:
  // squaring a difference gives the same bits as squaring its negation, so corner i's dot(v, v) is
  // corner i+2's dot(u, u).
  const Vec3 u0 = p1 - p0, v0 = p2 - p0;
  const Vec3 u1 = p2 - p1, v1 = p0 - p1;
  const Vec3 u2 = p0 - p2, v2 = p1 - p2;
  const double l0 = dot(u0, u0), l1 = dot(u1, u1), l2 = dot(u2, u2);
  // is_degenerate(p0, p1, p2), on the shared terms. A non-degenerate face has no zero-length edge, so
  // no cosine divides by zero.
  const double l = std::max({l0, l1, l2});
  if (squared_norm(cross(u0, v0)) <= kDegenerateSine * kDegenerateSine * l * l) return 1.0;
  const double c0 = dot(u0, v0) / std::sqrt(l0 * l2);
  const double c1 = dot(u1, v1) / std::sqrt(l1 * l0);
  const double c2 = dot(u2, v2) / std::sqrt(l2 * l1);
  return std::max(std::max(c0, c1), c2);
}

}  // namespace mesh567::numeric
