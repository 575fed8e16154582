#include "core/input/input_gate.hpp"

#include <algorithm>
#include <cmath>

namespace mesh567 {

InputGate::InputGate(const TriangleSoup& soup) {
  double scale = 0.0;
  Vec3 lo = soup.positions.empty() ? Vec3{} : soup.positions.front();
  Vec3 hi = lo;
  for (const Vec3& p : soup.positions) {
    scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  thinnest_ = 1e-10 * std::max(scale, norm(hi - lo));
}

bool InputGate::rejects(const Vec3& a, const Vec3& b, const Vec3& c) const {
  const Vec3 n = cross(b - a, c - a);
  if (n == Vec3{}) return true;
  const double longest2 = std::max({squared_norm(b - a), squared_norm(c - b), squared_norm(a - c)});
  return squared_norm(n) <= (thinnest_ * thinnest_) * longest2;
}

}  // namespace mesh567
