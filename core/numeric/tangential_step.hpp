#pragma once
//! One step of tangential relaxation (ALGORITHM.md §0.3 "Tangential step"): a vertex moves towards a
//! target only within the plane its surface normal defines, so smoothing spreads vertices along the
//! surface instead of pulling them into it.

#include "core/vec3.hpp"

namespace mesh567::numeric {

//! With d = target - p: p + speed * (d - dot(d, normal) * normal), per component, left to right.
//! `normal` is a unit vector or zero (then the step is the plain p + speed * d).
Vec3 tangential_step(const Vec3& p, const Vec3& target, const Vec3& normal, double speed);

}  // namespace mesh567::numeric
