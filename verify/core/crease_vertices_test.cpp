// crease_analysis (ALGORITHM.md 5.2) against the brute force of verify/support/brute_force_creases, which
// counts every vertex's crease edges from a map of each edge's two faces and finds features by comparing
// every pair of a vertex's faces: the crease vertices (exactly two crease edges, with their ends) and the
// tips (features with none or one) are the same, with the features at hand or without, on generated
// meshes, sharp boxes and cones at several rigidities; the generators give tips of both kinds in a
// stated share of the cases. Hand-built: a cone's apex (no crease edge) and the end of a crease line
// (one) are tips, a box's corner (three) and a vertex on a crease line (two) are not.
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <set>
#include <vector>

#include "core/crease_vertices.hpp"
#include "core/feature_vertices.hpp"
#include "core/validate.hpp"
#include "verify/support/brute_force_creases.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/cones.hpp"
#include "verify/support/mesh_invariants.hpp"
#include "verify/support/sharp_box.hpp"

namespace mesh567::verify {
namespace {

// Tips come from the cones (the apex, depending on the height and the rigidity), the stress meshes'
// bipyramid apexes and octahedra, and closed meshes at the higher rigidities; boxes have none. Measured
// over the default run's 100 cases: a tip with no crease edge in 23% of them, one with one in 18% (24-28%
// and 17-24% for seeds 1, 2 and 3); at least 10% of each is asked.
TEST(CreaseAnalysis, CreasesAndTipsAsByBruteForce) {
  std::size_t cases = 0, with_bare_tip = 0, with_crease_end = 0;
  const bool passed = rc::check("crease analysis against brute force", [&] {
    const TriangleSoup soup = *rc::gen::weightedOneOf<TriangleSoup>(
        {{2, any_mesh()}, {1, sharp_box()}, {1, crowded_crease_box()}, {4, cones()}});
    const double rigidity = *rc::gen::element(-0.5, 0.15, 0.5, 0.9, 0.999);
    const BruteForceCreases expected = brute_force_creases(soup, rigidity);
    const std::vector<bool> features = feature_vertices(soup, rigidity);
    RC_ASSERT(features == expected.features);
    const CreaseAnalysis analysis = crease_analysis(soup, rigidity, features);
    RC_ASSERT(analysis.creases == expected.creases());
    RC_ASSERT(analysis.tips == expected.tips());
    RC_ASSERT(crease_vertices(soup, rigidity) == analysis.creases);
    RC_ASSERT(crease_vertices(soup, rigidity, features) == analysis.creases);
    bool bare_tip = false, crease_end = false;
    for (VertexIndex v = 0; v < soup.positions.size(); ++v) {
      if (!expected.tip(v)) continue;
      (expected.crease_neighbours[v].empty() ? bare_tip : crease_end) = true;
    }
    RC_CLASSIFY(bare_tip, "a tip with no crease edge");
    RC_CLASSIFY(crease_end, "a tip with one crease edge");
    ++cases;
    with_bare_tip += bare_tip ? 1U : 0U;
    with_crease_end += crease_end ? 1U : 0U;
  });
  EXPECT_TRUE(passed);
  ASSERT_GT(cases, 0U);
  const auto share = [&](std::size_t k) { return verify::percent(k, cases); };
  std::printf("%zu cases: a tip with no crease edge in %.0f%%, one with one crease edge in %.0f%%\n", cases,
              share(with_bare_tip), share(with_crease_end));
  EXPECT_GE(share(with_bare_tip), 10.0);
  EXPECT_GE(share(with_crease_end), 10.0);
}

//! The vertices of `soup` that crease_analysis at `rigidity` calls tips.
std::set<VertexIndex> tips_of(const TriangleSoup& soup, double rigidity) {
  const std::vector<bool> tips = crease_analysis(soup, rigidity, feature_vertices(soup, rigidity)).tips;
  std::set<VertexIndex> out;
  for (VertexIndex v = 0; v < tips.size(); ++v) {
    if (tips[v]) out.insert(v);
  }
  return out;
}

// verify::cone(12, 2, spike) at rigidity 0.15 (its sketch and dot products are in verify/support/cones.hpp):
// without a spike the apex is a feature with no crease edge; with one the edge from the apex to the spike
// is the one crease edge at the apex, the end of the crease line that runs along it into the spike's
// corner. The rim is a crease line of vertices with two crease edges each; the spike has three.
TEST(CreaseAnalysis, ConeApexAndCreaseLineEndAreTipsCornerAndCreaseLineAreNot) {
  constexpr double kRigidity = 0.15;
  const VertexIndex apex = 0, spike = 1, centre = 13;
  const TriangleSoup round = cone(12, 2.0, 0.0);
  ASSERT_TRUE(validate(round).valid);
  const BruteForceCreases round_creases = brute_force_creases(round, kRigidity);
  ASSERT_TRUE(round_creases.features[apex]);
  ASSERT_TRUE(round_creases.crease_neighbours[apex].empty());
  EXPECT_EQ(tips_of(round, kRigidity), std::set<VertexIndex>{apex});
  const std::vector<std::optional<CreaseEnds>> round_rim = crease_vertices(round, kRigidity);
  for (VertexIndex b = 1; b <= 12; ++b) {
    ASSERT_EQ(round_creases.crease_neighbours[b].size(), 2U) << b;
    EXPECT_TRUE(round_rim[b]) << b;
  }
  EXPECT_FALSE(round_creases.features[centre]);

  const TriangleSoup pointed = cone(12, 2.0, 1.0);
  ASSERT_TRUE(validate(pointed).valid);
  const BruteForceCreases pointed_creases = brute_force_creases(pointed, kRigidity);
  ASSERT_EQ(pointed_creases.crease_neighbours[apex], std::set<VertexIndex>{spike});
  ASSERT_EQ(pointed_creases.crease_neighbours[spike].size(), 3U);
  EXPECT_EQ(tips_of(pointed, kRigidity), std::set<VertexIndex>{apex});
  const std::vector<std::optional<CreaseEnds>> pointed_rim = crease_vertices(pointed, kRigidity);
  EXPECT_FALSE(pointed_rim[apex]);
  EXPECT_FALSE(pointed_rim[spike]);
  for (VertexIndex b = 2; b <= 12; ++b) EXPECT_TRUE(pointed_rim[b]) << b;

  // A box: its corners have three crease edges each, the vertices inside its edges two, the others none
  // and are no features.
  const TriangleSoup box = sharp_box({0.0, 0.5, 2.0}, {0.0, 1.0}, {0.0, 1.0});
  ASSERT_TRUE(validate(box).valid);
  const BruteForceCreases box_creases = brute_force_creases(box, kRigidity);
  std::size_t corners = 0, on_lines = 0;
  for (VertexIndex v = 0; v < box.positions.size(); ++v) {
    corners += box_creases.crease_neighbours[v].size() == 3 ? 1U : 0U;
    on_lines += box_creases.crease_neighbours[v].size() == 2 ? 1U : 0U;
  }
  ASSERT_EQ(corners, 8U);
  ASSERT_EQ(on_lines, 4U);
  EXPECT_TRUE(tips_of(box, kRigidity).empty());
}

}  // namespace
}  // namespace mesh567::verify
