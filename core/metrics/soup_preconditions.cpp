#include "core/metrics/soup_preconditions.hpp"

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace mesh567::metrics {

void require_measurable(const TriangleSoup& soup, std::string_view caller) {
  const std::string who(caller);
  if (soup.triangles.empty()) throw std::invalid_argument(who + ": the mesh has no triangles");
  if (soup.triangles.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument(who + ": 2^32 - 1 or more triangles");
  }
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    for (const VertexIndex v : soup.triangles[f]) {
      if (v >= soup.positions.size()) {
        throw std::invalid_argument(who + ": triangle " + std::to_string(f) + " has vertex index " +
                                    std::to_string(v) + " out of range");
      }
      if (!is_finite(soup.positions[v])) {
        throw std::invalid_argument(who + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
      }
    }
  }
}

}  // namespace mesh567::metrics
