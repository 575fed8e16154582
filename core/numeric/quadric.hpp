#pragma once
//! Garland-Heckbert plane quadrics. A quadric is the symmetric 4x4 matrix [A b; b^T c] with
//! Q(p) = p^T A p + 2 b^T p + c; for the plane n.p + d = 0 with unit n it is [n n^T, d n; d n^T, d^2] and
//! Q(p) is the squared distance of p to the plane. Every formula below is written out in the order it is
//! evaluated (left to right, no fused multiply-add), so a second implementation reproduces the bits.

#include <optional>

#include "core/vec3.hpp"

namespace mesh567::numeric {

//! The ten distinct entries: A = [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]], b = (xw, yw, zw), c = ww.
struct Quadric {
  double xx = 0.0, xy = 0.0, xz = 0.0, xw = 0.0;
  double yy = 0.0, yz = 0.0, yw = 0.0;
  double zz = 0.0, zw = 0.0;
  double ww = 0.0;

  friend constexpr bool operator==(const Quadric&, const Quadric&) = default;
};

//! Entry-wise a + b, each entry as (a.e + b.e). Not associative in floating point: callers fix the order.
//! Inline, like evaluate(): decimation sums and evaluates quadrics for every edge it evaluates.
inline Quadric operator+(const Quadric& a, const Quadric& b) {
  return {a.xx + b.xx, a.xy + b.xy, a.xz + b.xz, a.xw + b.xw, a.yy + b.yy,
          a.yz + b.yz, a.yw + b.yw, a.zz + b.zz, a.zw + b.zw, a.ww + b.ww};
}

//! The quadric of the plane through the face (p0, p1, p2), corners in canonical order: n = unit_normal
//! (face_geometry.hpp), d = -dot(n, p0); entries xx = n.x*n.x, xy = n.x*n.y, xz = n.x*n.z, xw = n.x*d,
//! yy = n.y*n.y, yz = n.y*n.z, yw = n.y*d, zz = n.z*n.z, zw = n.z*d, ww = d*d. A degenerate face (zero
//! area vector) gives the zero quadric.
Quadric face_quadric(const Vec3& p0, const Vec3& p1, const Vec3& p2);

//! Q(p), evaluated as
//!   ((((((((xx*x*x + 2*xy*x*y) + 2*xz*x*z) + 2*xw*x) + yy*y*y) + 2*yz*y*z) + 2*yw*y) + zz*z*z) + 2*zw*z) + ww
//! where each product is taken left to right (2*xy*x*y = ((2*xy)*x)*y).
inline double evaluate(const Quadric& q, const Vec3& p) {
  const double x = p.x;
  const double y = p.y;
  const double z = p.z;
  double sum = q.xx * x * x;
  sum = sum + 2.0 * q.xy * x * y;
  sum = sum + 2.0 * q.xz * x * z;
  sum = sum + 2.0 * q.xw * x;
  sum = sum + q.yy * y * y;
  sum = sum + 2.0 * q.yz * y * z;
  sum = sum + 2.0 * q.yw * y;
  sum = sum + q.zz * z * z;
  sum = sum + 2.0 * q.zw * z;
  return sum + q.ww;
}

//! The conditioning bound of optimum(): A is accepted when det(A) > kWellConditioned * t*t*t, t = trace(A).
//! For a sum of unit-normal plane quadrics A's eigenvalues are >= 0 and sum to t, so det / t^3 is at most
//! 1/27 and is small exactly when the planes nearly share a direction (a flat or cylindrical patch), where
//! the minimiser is ill-defined.
inline constexpr double kWellConditioned = 1e-4;

//! The minimiser of Q, p = -A^{-1} b, when A passes the conditioning test; std::nullopt otherwise.
//! Computed by cofactors:
//!   c00 = yy*zz - yz*yz, c01 = xz*yz - xy*zz, c02 = xy*yz - xz*yy,
//!   c11 = xx*zz - xz*xz, c12 = xy*xz - xx*yz, c22 = xx*yy - xy*xy,
//!   det = (xx*c00 + xy*c01) + xz*c02, t = (xx + yy) + zz,
//!   accepted iff t > 0 and det > kWellConditioned*t*t*t (left to right),
//!   p.x = -(((c00*xw + c01*yw) + c02*zw) / det),
//!   p.y = -(((c01*xw + c11*yw) + c12*zw) / det),
//!   p.z = -(((c02*xw + c12*yw) + c22*zw) / det).
std::optional<Vec3> optimum(const Quadric& q);

}  // namespace mesh567::numeric
