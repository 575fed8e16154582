// sorted_face_sides is a counting sort by the smaller endpoint: it must give exactly the order a
// comparison sort of every well-formed face's sides by (low, high, face) gives, on any soup, malformed
// faces, repeated faces and unused vertices included. (crease_vertices, which pairs the sides up, is tested
// against a brute force in crease_vertices_test.cpp.)
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <tuple>
#include <vector>

#include "core/face_sides.hpp"
#include "verify/support/closed_mesh_generators.hpp"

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

}  // namespace
}  // namespace mesh567::verify
