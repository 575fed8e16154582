#include "optimized/cached_valences.hpp"

namespace mesh567::optimized {

std::string cached_valence_problem(const HalfEdgeMesh& mesh, const std::vector<std::uint8_t>& cached) {
  for (Index v = 0; v < mesh.vertex_slots(); ++v) {
    if (!mesh.vertex_live(v)) continue;
    const Index valence = mesh.valence(v);
    if (valence != cached[v] || valence < 5 || valence > 7) {
      return "vertex " + std::to_string(v) + " has valence " + std::to_string(valence) + ", cached " +
             std::to_string(cached[v]);
    }
  }
  return {};
}

}  // namespace mesh567::optimized
