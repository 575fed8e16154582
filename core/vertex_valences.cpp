#include "core/vertex_valences.hpp"

#include "core/face_sides.hpp"

namespace mesh567 {

std::vector<int> vertex_valences(const TriangleSoup& soup) {
  std::vector<int> valence(soup.positions.size(), 0);
  const std::vector<FaceSide> sides = sorted_face_sides(soup);
  for (std::size_t i = 0; i < sides.size(); ++i) {
    if (i > 0 && sides[i].low == sides[i - 1].low && sides[i].high == sides[i - 1].high) continue;
    ++valence[sides[i].low];
    ++valence[sides[i].high];
  }
  return valence;
}

}  // namespace mesh567
