// Welding coincident vertices: what merges, what order survives, what is dropped.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <set>
#include <stdexcept>

#include "core/weld.hpp"

namespace mesh567 {
namespace {

TEST(Weld, MergesExactlyEqualPositionsKeepingFirstOccurrencesInOrder) {
  // Vertices 3 and 4 repeat 1 and 0; 5 differs from 0 by one ulp and stays.
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0}, {0, 0, 1e-300}};
  soup.colors = {{1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}, {5, 5, 5}, {6, 6, 6}};
  soup.triangles = {{0, 1, 2}, {4, 3, 5}};
  const WeldResult result = weld_coincident_vertices(soup);
  EXPECT_EQ(result.vertices_merged, 2U);
  EXPECT_EQ(result.faces_dropped, 0U);
  EXPECT_EQ(soup.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1e-300}}));
  EXPECT_EQ(soup.colors, (std::vector<Rgb>{{1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {6, 6, 6}}));
  EXPECT_EQ(soup.triangles, (std::vector<Triangle>{{0, 1, 2}, {0, 1, 3}}));
}

TEST(Weld, NegativeZeroEqualsZero) {
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {-0.0, 0, -0.0}, {1, 0, 0}, {0, 1, 0}};
  soup.triangles = {{1, 2, 3}};
  EXPECT_EQ(weld_coincident_vertices(soup).vertices_merged, 1U);
  EXPECT_EQ(soup.triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST(Weld, DropsTrianglesThatCollapse) {
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}};
  soup.triangles = {{0, 1, 2}, {0, 3, 1}, {2, 1, 0}};
  const WeldResult result = weld_coincident_vertices(soup);
  EXPECT_EQ(result.faces_dropped, 1U);
  EXPECT_EQ(soup.triangles, (std::vector<Triangle>{{0, 1, 2}, {2, 1, 0}}));
}

TEST(Weld, RejectsBadIndicesAndColourCountsWithoutChangingTheSoup) {
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {0, 0, 0}, {0, 1, 0}};
  soup.triangles = {{0, 1, 3}};
  const TriangleSoup before = soup;
  EXPECT_THROW(weld_coincident_vertices(soup), std::invalid_argument);
  EXPECT_EQ(soup, before);
  soup.triangles = {{0, 1, 2}};
  soup.colors = {{1, 2, 3}};
  EXPECT_THROW(weld_coincident_vertices(soup), std::invalid_argument);
}

// On random soups drawn from a small grid (so that positions repeat often): afterwards positions are
// distinct, every triangle's corners map to the same positions as before, and welding again changes nothing.
RC_GTEST_PROP(Weld, ResultIsDistinctFaithfulAndIdempotent, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 40);
  TriangleSoup soup;
  for (std::size_t i = 0; i < n; ++i) {
    soup.positions.push_back({static_cast<double>(*rc::gen::inRange(-1, 2)), static_cast<double>(*rc::gen::inRange(-1, 2)),
                              *rc::gen::element(0.0, -0.0, 0.5)});
  }
  const auto faces = *rc::gen::inRange<std::size_t>(0, 30);
  for (std::size_t f = 0; f < faces; ++f) {
    soup.triangles.push_back({*rc::gen::inRange<VertexIndex>(0, static_cast<VertexIndex>(n)),
                              *rc::gen::inRange<VertexIndex>(0, static_cast<VertexIndex>(n)),
                              *rc::gen::inRange<VertexIndex>(0, static_cast<VertexIndex>(n))});
  }
  const TriangleSoup before = soup;
  const WeldResult result = weld_coincident_vertices(soup);
  RC_ASSERT(result.vertices_merged + soup.positions.size() == before.positions.size());
  RC_ASSERT(result.faces_dropped + soup.triangles.size() == before.triangles.size());
  for (std::size_t i = 0; i < soup.positions.size(); ++i) {
    for (std::size_t j = i + 1; j < soup.positions.size(); ++j) {
      RC_ASSERT(!(soup.positions[i] == soup.positions[j]));
    }
  }
  std::size_t kept = 0;
  for (const Triangle& old : before.triangles) {
    const bool collapses = before.positions[old[0]] == before.positions[old[1]] ||
                           before.positions[old[1]] == before.positions[old[2]] ||
                           before.positions[old[2]] == before.positions[old[0]];
    if (collapses) {
      continue;
    }
    RC_ASSERT(kept < soup.triangles.size());
    for (std::size_t c = 0; c < 3; ++c) {
      RC_ASSERT(soup.positions[soup.triangles[kept][c]] == before.positions[old[c]]);
    }
    ++kept;
  }
  RC_ASSERT(kept == soup.triangles.size());
  const TriangleSoup once = soup;
  const WeldResult again = weld_coincident_vertices(soup);
  RC_ASSERT(again.vertices_merged == 0U && again.faces_dropped == 0U);
  RC_ASSERT(soup == once);
}

}  // namespace
}  // namespace mesh567
