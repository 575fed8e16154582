#include "core/phases/length_rules.hpp"

#include <cmath>
#include <numbers>

namespace mesh567 {

LengthTargets length_targets(double input_area, std::size_t faces) {
  LengthTargets targets;
  const double f = static_cast<double>(faces);
  targets.target = std::sqrt((4.0 * input_area) / (std::sqrt(3.0) * f));
  targets.shortest = 0.8 * targets.target;
  targets.longest = (4.0 / 3.0) * targets.target;
  targets.min_faces = static_cast<std::size_t>(std::floor(0.99 * f));
  targets.max_faces = static_cast<std::size_t>(std::floor(1.04 * f));
  return targets;
}

CollapseAttempts collapse_attempts(LengthRole x, LengthRole y, bool crease_edge) {
  const bool x_free = x == LengthRole::kFree;
  const bool y_free = y == LengthRole::kFree;
  if (x_free && y_free) return {{true, false}, 1};
  if (x_free || y_free) return {{x_free, false}, 1};
  CollapseAttempts attempts;
  if (!crease_edge) return attempts;
  if (x == LengthRole::kCrease) attempts.removes_x[attempts.count++] = true;
  if (y == LengthRole::kCrease) attempts.removes_x[attempts.count++] = false;
  return attempts;
}

bool split_allowed(LengthRole x, LengthRole y, bool crease_edge) {
  const bool x_free = x == LengthRole::kFree;
  const bool y_free = y == LengthRole::kFree;
  if (x_free != y_free) return false;
  return x_free || !crease_edge;
}

bool keeps_shape(double worst, double old_worst) {
  static const double fifteen_degrees = std::cos(15.0 * std::numbers::pi / 180.0);
  return worst <= std::max(old_worst, fifteen_degrees);
}

numeric::StarLanding land_midpoint(const numeric::SurfaceStars& stars, const Vec3& pa, VertexIndex ca, const Vec3& pb,
                                   VertexIndex cb) {
  const Vec3 midpoint = (pa + pb) * 0.5;
  const numeric::StarLanding on_a = numeric::land_on_star(stars, midpoint, ca);
  const numeric::StarLanding on_b = numeric::land_on_star(stars, midpoint, cb);
  return on_b.distance2 < on_a.distance2 ? on_b : on_a;
}

std::optional<long> final_valence_deviation(std::span<const ValenceChange> changes) {
  long deviation = 0;
  for (std::size_t i = 0; i < changes.size(); ++i) {
    bool counted = false;
    for (std::size_t j = 0; j < i; ++j) counted = counted || changes[j].vertex == changes[i].vertex;
    if (counted) continue;
    long final_valence = changes[i].before;
    for (std::size_t j = i; j < changes.size(); ++j) {
      if (changes[j].vertex == changes[i].vertex) final_valence += changes[j].change;
    }
    if (final_valence < 5 || final_valence > 7) return std::nullopt;
    deviation += valence_deviation(final_valence);
  }
  return deviation;
}

}  // namespace mesh567
