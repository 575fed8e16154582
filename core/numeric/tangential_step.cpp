#include "core/numeric/tangential_step.hpp"

namespace mesh567::numeric {

Vec3 tangential_step(const Vec3& p, const Vec3& target, const Vec3& normal, double speed) {
  const Vec3 d = target - p;
  return p + speed * (d - dot(d, normal) * normal);
}

}  // namespace mesh567::numeric
