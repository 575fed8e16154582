#include "core/decimation_rules.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mesh567 {

void check_decimate_options(const DecimateOptions& options) {
  if (!std::isfinite(options.flip_flatness) || !std::isfinite(options.length_weight) || options.length_weight < 0.0 ||
      !std::isfinite(options.slide_tolerance) || options.slide_tolerance < 0.0) {
    throw std::invalid_argument(
        "decimate: flip_flatness must be finite, length_weight and slide_tolerance finite and >= 0");
  }
  if (options.regularity_weight > kMaxRegularityWeight) {
    throw std::invalid_argument("decimate: regularity_weight must be at most " +
                                std::to_string(kMaxRegularityWeight));
  }
}

bool flat_enough(std::span<const Vec3> normals, const Vec3& n1, const Vec3& n2, double flatness) {
  for (const Vec3& n : normals) {
    if (n == Vec3{}) return false;
    if (!(dot(n, n1) >= flatness) || !(dot(n, n2) >= flatness)) return false;
  }
  return true;
}

bool crease_slides(const numeric::Quadric& q, const Vec3& pa, const Vec3& pb, double tolerance) {
  if (!(tolerance > 0.0)) return false;
  const double error = std::min(numeric::evaluate(q, pa), numeric::evaluate(q, pb));
  return error <= tolerance * squared_norm(pb - pa);
}

bool slide_lands_on_b(const numeric::Quadric& q, const Vec3& pa, const Vec3& pb) {
  return numeric::evaluate(q, pb) < numeric::evaluate(q, pa);
}

Vec3 unprojected_target(const numeric::Quadric& q, const Vec3& pa, const Vec3& pb) {
  const Vec3 mid = (pa + pb) * 0.5;
  // An optimum farther from the midpoint than the edge is long comes from nearly parallel planes even
  // when the determinant test passes; the endpoint candidates are safer there.
  if (const std::optional<Vec3> best = numeric::optimum(q)) {
    if (squared_norm(*best - mid) <= squared_norm(pb - pa)) return *best;
  }
  const std::array<Vec3, 3> candidates{pa, pb, mid};
  Vec3 chosen = candidates[0];
  double chosen_error = numeric::evaluate(q, chosen);
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    const double error = numeric::evaluate(q, candidates[i]);
    if (error < chosen_error) {
      chosen = candidates[i];
      chosen_error = error;
    }
  }
  return chosen;
}

}  // namespace mesh567
