#include "core/numeric/closest_point.hpp"

namespace mesh567::numeric {

Vec3 segment_closest_point(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = squared_norm(ab);
  if (length2 == 0.0) return a;
  double t = dot(p - a, ab) / length2;
  if (t < 0.0) t = 0.0;
  if (t > 1.0) t = 1.0;
  return a + t * ab;
}

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = dot(ab, ap);
  const double d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;

  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp);
  const double d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;

  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp);
  const double d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;

  const double va = d3 * d6 - d5 * d4;
  const double along_bc = d4 - d3;
  const double along_cb = d5 - d6;
  if (va <= 0.0 && along_bc >= 0.0 && along_cb >= 0.0) {
    return b + (along_bc / (along_bc + along_cb)) * (c - b);
  }

  const double s = va + vb + vc;
  if (s > 0.0) return a + (vb / s) * ab + (vc / s) * ac;

  // Collinear corners can slip past every region test; the nearest edge point is then the answer.
  const Vec3 candidates[3] = {segment_closest_point(p, a, b), segment_closest_point(p, b, c),
                              segment_closest_point(p, c, a)};
  Vec3 best = candidates[0];
  double best_distance2 = squared_norm(p - best);
  for (int i = 1; i < 3; ++i) {
    const double distance2 = squared_norm(p - candidates[i]);
    if (distance2 < best_distance2) {
      best = candidates[i];
      best_distance2 = distance2;
    }
  }
  return best;
}

}  // namespace mesh567::numeric
