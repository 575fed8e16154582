#include "verify/support/tip_reach.hpp"

#include <algorithm>
#include <cmath>

namespace mesh567::verify {

double target_edge_by_the_formula(const TriangleSoup& input, std::size_t faces) {
  double area = 0.0;
  for (Triangle t : input.triangles) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    const std::vector<Vec3>& p = input.positions;
    area += 0.5 * norm(cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]));
  }
  return std::sqrt((4.0 * area) / (std::sqrt(3.0) * static_cast<double>(faces)));
}

bool within_reach_of_tip(const Vec3& p, const TriangleSoup& input, VertexIndex v, std::size_t faces) {
  return norm(p - input.positions[v]) <= 0.25 * target_edge_by_the_formula(input, faces) * (1.0 + 1e-12);
}

}  // namespace mesh567::verify
