#pragma once
//! Per-face formulas shared by both implementations. Every function takes the face's corners in the
//! canonical order of ALGORITHM.md (rotated so the smallest vertex index comes first, orientation kept):
//! the results are then the same bits in every implementation built with -ffp-contract=off.

#include <algorithm>
#include <cmath>

#include "core/vec3.hpp"

namespace mesh567::numeric {

//! The sine bound of is_degenerate.
inline constexpr double kDegenerateSine = 1e-6;

// These three are inline: the guards of decimation and enhancement evaluate them for every face around
// every candidate, and a call per evaluation cost about a tenth of both phases.

//! Twice the area vector: cross(p1 - p0, p2 - p0), components in the order of core/vec3.hpp.
inline Vec3 area_vector(const Vec3& p0, const Vec3& p1, const Vec3& p2) { return cross(p1 - p0, p2 - p0); }

//! area_vector / norm(area_vector), or the zero vector when the area vector is zero (a degenerate face
//! has no direction; callers treat a zero normal as "fails every test").
inline Vec3 unit_normal(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const Vec3 n = area_vector(p0, p1, p2);
  const double length = norm(n);
  if (length == 0.0) return {};
  return n / length;
}

//! True when the face is a sliver or worse: |n|^2 <= kDegenerateSine^2 * l^2 * l^2, where n is
//! area_vector and l is the largest of squared_norm(p1 - p0), squared_norm(p2 - p1), squared_norm(p0 - p2).
//! |n| / l is about the sine of the smallest angle, so the test does not depend on the mesh's scale.
inline bool is_degenerate(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const double nn = squared_norm(area_vector(p0, p1, p2));
  const double l = std::max({squared_norm(p1 - p0), squared_norm(p2 - p1), squared_norm(p0 - p2)});
  return nn <= kDegenerateSine * kDegenerateSine * l * l;
}

//! The cosine of the face's smallest angle: 1 when is_degenerate, otherwise the largest of the corner
//! cosines dot(u, v) / sqrt(dot(u, u) * dot(v, v)), u = p[i+1] - p[i] and v = p[i+2] - p[i], taken as
//! max(max(c0, c1), c2). Smaller is better shaped; 0.5 for an equilateral face (ALGORITHM.md 0.3).
double largest_cosine(const Vec3& p0, const Vec3& p1, const Vec3& p2);

//! The cosine bound of is_cap: cos 140 degrees, to three places.
inline constexpr double kCapCosine = -0.766;

//! True when the face (apex, a, b) is a cap at `apex`: dot(u, v) < kCapCosine * sqrt(dot(u, u) * dot(v, v))
//! with u = a - apex, v = b - apex, so its angle there is above about 140 degrees; a zero side is no cap.
//! The result does not depend on the order of a and b (ALGORITHM.md 0.3). A cap's normal says little about
//! the surface: its apex is close to the side (a, b).
inline bool is_cap(const Vec3& apex, const Vec3& a, const Vec3& b) {
  const Vec3 u = a - apex, v = b - apex;
  return dot(u, v) < kCapCosine * std::sqrt(dot(u, u) * dot(v, v));
}

}  // namespace mesh567::numeric
