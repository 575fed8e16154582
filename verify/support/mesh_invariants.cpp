#include "verify/support/mesh_invariants.hpp"

#include <algorithm>
#include <utility>

#include "core/validate.hpp"

namespace mesh567::verify {

std::vector<std::set<VertexIndex>> one_rings(const TriangleSoup& soup) {
  std::vector<std::set<VertexIndex>> n(soup.positions.size());
  for (const Triangle& t : soup.triangles) {
    for (std::size_t k = 0; k < 3; ++k) n[t[k]].insert(t[(k + 1) % 3]);
  }
  return n;
}

std::vector<std::size_t> valence_counts(const TriangleSoup& soup) {
  std::vector<std::size_t> counts(9, 0);  // counts[8] collects everything above 7
  for (const auto& s : one_rings(soup)) ++counts[std::min<std::size_t>(s.size(), 8)];
  return counts;
}

std::size_t valence_count_outside_567(const TriangleSoup& soup) {
  const std::vector<std::size_t> counts = valence_counts(soup);
  return soup.positions.size() - counts[5] - counts[6] - counts[7];
}

long euler_characteristic(const TriangleSoup& soup) {
  std::set<std::pair<VertexIndex, VertexIndex>> edges;
  for (const Triangle& t : soup.triangles) {
    for (std::size_t k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  }
  return static_cast<long>(soup.positions.size()) - static_cast<long>(edges.size()) +
         static_cast<long>(soup.triangles.size());
}

std::string validity_or_euler_violation(const TriangleSoup& input, const TriangleSoup& output) {
  const ValidationReport report = validate(output);
  if (!report.valid) return "invalid output: " + (report.problems.empty() ? "" : report.problems.front());
  if (euler_characteristic(output) != euler_characteristic(input)) return "Euler characteristic changed";
  return {};
}

}  // namespace mesh567::verify
