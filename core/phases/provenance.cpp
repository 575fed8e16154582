#include "core/phases/provenance.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace mesh567 {
namespace {

std::size_t slot(const std::array<VertexIndex, 3>& host, VertexIndex vertex) {
  for (std::size_t k = 0; k < 3; ++k) {
    if (host[k] == vertex) return k;
  }
  throw std::logic_error("vertex " + std::to_string(vertex) + " is not a corner of its host face");
}

}  // namespace

Provenance compose_provenance(const std::array<VertexIndex, 3>& host, const std::array<Rational, 3>& bary,
                              const std::array<VertexIndex, 3>& corners, VertexIndex input_vertices,
                              const std::vector<Provenance>& earlier) {
  Provenance result{host, {}};
  // Zero terms are skipped: the sums are exact, and most terms are zero (spoke points, input corners).
  for (std::size_t c = 0; c < 3; ++c) {
    if (bary[c].sign() == 0) continue;
    if (corners[c] < input_vertices) {
      result.bary[slot(host, corners[c])] += bary[c];
      continue;
    }
    const Provenance& corner = earlier.at(corners[c] - input_vertices);
    for (std::size_t k = 0; k < 3; ++k) {
      if (corner.bary[k].sign() != 0) result.bary[slot(host, corner.host[k])] += bary[c] * corner.bary[k];
    }
  }
  return result;
}

Vec3 provenance_position(const Provenance& provenance, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const double w0 = provenance.bary[0].to_double();
  const double w1 = provenance.bary[1].to_double();
  const double w2 = provenance.bary[2].to_double();
  return {w0 * p0.x + w1 * p1.x + w2 * p2.x, w0 * p0.y + w1 * p1.y + w2 * p2.y, w0 * p0.z + w1 * p1.z + w2 * p2.z};
}

}  // namespace mesh567
