// sorted_face_sides is a counting sort by the smaller endpoint: it must give exactly the order a
// comparison sort of every well-formed face's sides by (low, high, face) gives, on any soup, malformed
// faces, repeated faces and unused vertices included. crease_vertices with the features at hand (it pairs
// up only the sides between two feature vertices) must find what pairing up every edge by brute force finds.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <tuple>
#include <vector>

#include "core/crease_vertices.hpp"
#include "core/face_sides.hpp"
#include "core/feature_vertices.hpp"
#include "core/numeric/face_geometry.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/sharp_box.hpp"

namespace mesh567::verify {
namespace {

std::vector<FaceSide> sides_by_comparison(const TriangleSoup& soup) {
  std::vector<FaceSide> sides;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    if (!well_formed(t, soup.positions.size())) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      const VertexIndex from = t[c], to = t[(c + 1) % 3];
      sides.push_back({std::min(from, to), std::max(from, to), static_cast<std::uint32_t>(f), from < to});
    }
  }
  std::sort(sides.begin(), sides.end(), [](const FaceSide& a, const FaceSide& b) {
    return std::tie(a.low, a.high, a.face) < std::tie(b.low, b.high, b.face);
  });
  return sides;
}

RC_GTEST_PROP(FaceSides, SortedAsAComparisonSortOnAnySoup, ()) {
  TriangleSoup soup;
  soup.positions.resize(*rc::gen::inRange<std::size_t>(0, 12));
  const auto index = rc::gen::inRange<VertexIndex>(0, 14);  // a few out of range
  const std::size_t faces = *rc::gen::inRange<std::size_t>(0, 40);
  for (std::size_t f = 0; f < faces; ++f) soup.triangles.push_back({*index, *index, *index});
  RC_CLASSIFY(sides_by_comparison(soup).size() < 3 * faces, "malformed faces skipped");
  RC_ASSERT(sorted_face_sides(soup) == sides_by_comparison(soup));
}

RC_GTEST_PROP(FaceSides, SortedAsAComparisonSortOnClosedMeshes, ()) {
  const TriangleSoup soup = *any_mesh();
  RC_ASSERT(sorted_face_sides(soup) == sides_by_comparison(soup));
}

//! §5.2's crease vertices by brute force: every undirected edge's two faces from a map, without the
//! features.
std::vector<std::optional<CreaseEnds>> creases_by_brute_force(const TriangleSoup& soup, double rigidity) {
  std::map<std::pair<VertexIndex, VertexIndex>, std::vector<Vec3>> normals;
  for (const Triangle& face : soup.triangles) {
    Triangle t = face;
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    const Vec3 n = numeric::unit_normal(soup.positions[t[0]], soup.positions[t[1]], soup.positions[t[2]]);
    for (std::size_t c = 0; c < 3; ++c) {
      const VertexIndex u = t[c], w = t[(c + 1) % 3];
      normals[{std::min(u, w), std::max(u, w)}].push_back(n);
    }
  }
  std::vector<std::vector<VertexIndex>> ends(soup.positions.size());
  for (const auto& [edge, n] : normals) {
    if (!(dot(n[0], n[1]) < rigidity)) continue;
    ends[edge.first].push_back(edge.second);
    ends[edge.second].push_back(edge.first);
  }
  std::vector<std::optional<CreaseEnds>> creases(soup.positions.size());
  for (std::size_t v = 0; v < ends.size(); ++v) {
    if (ends[v].size() != 2) continue;
    creases[v] = CreaseEnds{std::min(ends[v][0], ends[v][1]), std::max(ends[v][0], ends[v][1])};
  }
  return creases;
}

RC_GTEST_PROP(CreaseVertices, AsByBruteForceWithTheFeaturesAtHand, ()) {
  const TriangleSoup soup = *rc::gen::oneOf(any_mesh(), sharp_box());
  const double rigidity = *rc::gen::element(-0.5, 0.15, 0.5, 0.9, 0.999);
  const std::vector<std::optional<CreaseEnds>> creases =
      crease_vertices(soup, rigidity, feature_vertices(soup, rigidity));
  RC_CLASSIFY(std::any_of(creases.begin(), creases.end(), [](const auto& c) { return c.has_value(); }),
              "some crease vertex");
  RC_ASSERT(creases == creases_by_brute_force(soup, rigidity));
}

}  // namespace
}  // namespace mesh567::verify
