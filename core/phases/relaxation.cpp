#include "core/phases/relaxation.hpp"

#include <algorithm>

#include "core/numeric/tangential_step.hpp"

namespace mesh567 {

numeric::StarLanding relaxation_proposal(std::vector<VertexIndex>& ring, const std::vector<Vec3>& start, VertexIndex v,
                                         VertexIndex correspondence, const Vec3& normal,
                                         const numeric::SurfaceStars& stars, double speed) {
  std::sort(ring.begin(), ring.end());
  Vec3 sum{};
  for (const VertexIndex w : ring) sum = sum + start[w];
  const Vec3 centroid = sum / static_cast<double>(ring.size());
  const Vec3 relaxed = numeric::tangential_step(start[v], centroid, normal, speed);
  return numeric::land_on_star(stars, relaxed, correspondence);
}

}  // namespace mesh567
