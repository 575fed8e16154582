#include "core/numeric/quadric.hpp"

#include "core/numeric/face_geometry.hpp"

namespace mesh567::numeric {

Quadric face_quadric(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const Vec3 n = unit_normal(p0, p1, p2);
  if (n == Vec3{}) return {};
  const double d = -dot(n, p0);
  return {n.x * n.x, n.x * n.y, n.x * n.z, n.x * d, n.y * n.y, n.y * n.z, n.y * d, n.z * n.z, n.z * d, d * d};
}

std::optional<Vec3> optimum(const Quadric& q) {
  const double c00 = q.yy * q.zz - q.yz * q.yz;
  const double c01 = q.xz * q.yz - q.xy * q.zz;
  const double c02 = q.xy * q.yz - q.xz * q.yy;
  const double c11 = q.xx * q.zz - q.xz * q.xz;
  const double c12 = q.xy * q.xz - q.xx * q.yz;
  const double c22 = q.xx * q.yy - q.xy * q.xy;
  const double det = q.xx * c00 + q.xy * c01 + q.xz * c02;
  const double trace = q.xx + q.yy + q.zz;
  if (!(trace > 0.0) || !(det > kWellConditioned * trace * trace * trace)) return std::nullopt;
  return Vec3{-((c00 * q.xw + c01 * q.yw + c02 * q.zw) / det), -((c01 * q.xw + c11 * q.yw + c12 * q.zw) / det),
              -((c02 * q.xw + c12 * q.yw + c22 * q.zw) / det)};
}

}  // namespace mesh567::numeric
