#include "core/phases/relaxation.hpp"

#include <algorithm>

#include "core/numeric/closest_point.hpp"
#include "core/numeric/tangential_step.hpp"

namespace mesh567 {
namespace {

Vec3 centroid(std::vector<VertexIndex>& ring, const std::vector<Vec3>& start) {
  std::sort(ring.begin(), ring.end());
  Vec3 sum{};
  for (const VertexIndex w : ring) sum = sum + start[w];
  return sum / static_cast<double>(ring.size());
}

}  // namespace

numeric::StarLanding relaxation_proposal(std::vector<VertexIndex>& ring, const std::vector<Vec3>& start, VertexIndex v,
                                         VertexIndex correspondence, const Vec3& normal,
                                         const numeric::SurfaceStars& stars, double speed) {
  const Vec3 relaxed = numeric::tangential_step(start[v], centroid(ring, start), normal, speed);
  return numeric::land_on_star(stars, relaxed, correspondence);
}

Vec3 slide_proposal(std::vector<VertexIndex>& ring, const std::vector<Vec3>& start, VertexIndex v,
                    VertexIndex input_vertex, const CreaseEnds& ends, const numeric::SurfaceStars& stars,
                    double speed) {
  // Only the component along the crease survives the landing on a segment, so no tangent plane is needed.
  const Vec3 relaxed = start[v] + speed * (centroid(ring, start) - start[v]);
  const std::vector<Vec3>& p = stars.positions();
  const Vec3 first = numeric::segment_closest_point(relaxed, p[input_vertex], p[ends[0]]);
  const Vec3 second = numeric::segment_closest_point(relaxed, p[input_vertex], p[ends[1]]);
  return squared_norm(relaxed - second) < squared_norm(relaxed - first) ? second : first;
}

}  // namespace mesh567
