// The generators promise closed, simplicial, outward-oriented, non-degenerate meshes of a requested genus
// and stress families with advertised valences; these properties check each promise against validate()
// and an independent brute-force count.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>
#include <tuple>
#include <utility>

#include "core/validate.hpp"
#include "verify/support/brute_force_counts.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "core/generate/self_intersections.hpp"

namespace mesh567::verify {
namespace {

using generate::first_self_intersection;

//! Twice the smallest face area relative to the longest edge squared: 0 for a degenerate face.
double worst_quality(const TriangleSoup& soup) {
  double worst = 1.0;
  for (const Triangle& t : soup.triangles) {
    const Vec3& a = soup.positions[t[0]];
    const Vec3& b = soup.positions[t[1]];
    const Vec3& c = soup.positions[t[2]];
    const double longest = std::max({squared_norm(b - a), squared_norm(c - b), squared_norm(a - c)});
    worst = std::min(worst, norm(cross(b - a, c - a)) / longest);
  }
  return worst;
}

bool has_coincident_positions(const TriangleSoup& soup) {
  std::vector<Vec3> p = soup.positions;
  const auto less = [](const Vec3& a, const Vec3& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
  std::sort(p.begin(), p.end(), less);
  return std::adjacent_find(p.begin(), p.end()) != p.end();
}

//! The smallest cosine of the angle between the normals of two faces sharing an edge: −1 for a surface
//! folded flat onto itself.
double sharpest_crease(const TriangleSoup& soup) {
  std::map<std::pair<VertexIndex, VertexIndex>, Vec3> normal_on;
  for (const Triangle& t : soup.triangles) {
    const Vec3& a = soup.positions[t[0]];
    const Vec3 n = cross(soup.positions[t[1]] - a, soup.positions[t[2]] - a);
    for (std::size_t c = 0; c < 3; ++c) normal_on[{t[c], t[(c + 1) % 3]}] = n / norm(n);
  }
  double sharpest = 1.0;
  for (const auto& [edge, n] : normal_on) sharpest = std::min(sharpest, dot(n, normal_on.at({edge.second, edge.first})));
  return sharpest;
}

//! The signed volume enclosed by each component is positive exactly when faces point outward.
void assert_outward(const TriangleSoup& soup) {
  for (const double volume : brute_force_component_volumes(soup)) RC_ASSERT(volume > 0.0);
}

void assert_closed_manifold(const TriangleSoup& soup) {
  const ValidationReport report = validate(soup);
  RC_ASSERT(report.problems == std::vector<std::string>{});
  RC_ASSERT(report.notes == std::vector<std::string>{});
  RC_ASSERT(brute_force_is_closed_oriented_manifold(soup));
  RC_ASSERT(!has_coincident_positions(soup));
  RC_ASSERT(worst_quality(soup) > 0.0);
  assert_outward(soup);
}

RC_GTEST_PROP(Generators, ClosedMeshIsAValidClosedManifoldWithEulerCharacteristicOfItsGenus, ()) {
  const int genus = *rc::gen::inRange(0, 11);
  const TriangleSoup soup = *closed_mesh_of_genus(genus);
  assert_closed_manifold(soup);
  const BruteForceCounts counts = brute_force_counts(soup);
  RC_ASSERT(counts.components.size() == 1u);
  RC_ASSERT(counts.components[0].euler_characteristic() == 2 - 2 * genus);
  RC_ASSERT(worst_quality(soup) >= 0.02 * (1.0 - 1e-9));
}

RC_GTEST_PROP(Generators, ClosedMeshHasNoRazorCreases, ()) {
  // The bases' sharpest crease is the coarsest torus's 120°; edits never make one sharper than acos(−0.75).
  RC_ASSERT(sharpest_crease(*closed_mesh()) >= -0.75);
}

RC_GTEST_PROP(Generators, ClosedMeshStaysWithinAFewThousandFaces, ()) {
  const TriangleSoup soup = *closed_mesh();
  RC_ASSERT(soup.triangles.size() <= 6000u);
}

RC_GTEST_PROP(Generators, StressMeshIsAValidClosedManifold, ()) {
  const TriangleSoup soup = *stress_mesh();
  assert_closed_manifold(soup);
}

RC_GTEST_PROP(Generators, SeveralComponentsAreEachClosedAndSeparate, ()) {
  const TriangleSoup soup = *several_components();
  assert_closed_manifold(soup);
  const BruteForceCounts counts = brute_force_counts(soup);
  RC_ASSERT(counts.components.size() >= 2u);
  RC_ASSERT(counts.components.size() <= 3u);
  for (const auto& component : counts.components) RC_ASSERT(component.euler_characteristic() % 2 == 0);
}

RC_GTEST_PROP(Generators, AnyMeshIsAValidClosedManifold, ()) { assert_closed_manifold(*any_mesh()); }

RC_GTEST_PROP(Generators, StressFamiliesReachLowAndHighValences, ()) {
  // Over many draws the stress families must produce both kinds of irregular vertex the pipeline removes.
  const auto meshes = *rc::gen::container<std::vector<TriangleSoup>>(40, stress_mesh());
  int low = 0;
  int high = 0;
  for (const TriangleSoup& soup : meshes) {
    for (const auto& [valence, count] : brute_force_counts(soup).valence_histogram) {
      if (valence <= 4) low += count;
      if (valence > 7) high += count;
    }
  }
  RC_ASSERT(low > 0);
  RC_ASSERT(high > 0);
}

RC_GTEST_PROP(Generators, MeshesAreEmbedded, ()) {
  // Later phases check for folded faces and smooth vertices; they need a surface that does not cross itself.
  const TriangleSoup soup = *any_mesh();
  RC_ASSERT(first_self_intersection(soup) == std::nullopt);
}

TEST(Generators, TheEmbeddingCheckFindsACrossing) {
  // Two tetrahedra pushed halfway into each other must be reported: the check itself can fail.
  const TriangleSoup soup = disjoint_union(tetrahedron(), tetrahedron(), {0.5, 0.1, 0.2});
  EXPECT_NE(first_self_intersection(soup), std::nullopt);
  EXPECT_EQ(first_self_intersection(disjoint_union(tetrahedron(), tetrahedron(), {3, 0, 0})), std::nullopt);
}

TEST(Generators, PlatonicSolidsHaveTheirValences) {
  const auto histogram = [](const TriangleSoup& soup) { return brute_force_counts(soup).valence_histogram; };
  EXPECT_EQ(histogram(tetrahedron()), (std::map<int, int>{{3, 4}}));
  EXPECT_EQ(histogram(octahedron()), (std::map<int, int>{{4, 6}}));
  EXPECT_EQ(histogram(icosahedron()), (std::map<int, int>{{5, 12}}));
  for (const TriangleSoup& soup : {tetrahedron(), octahedron(), icosahedron()}) {
    EXPECT_TRUE(validate(soup).valid);
    for (const Vec3& p : soup.positions) EXPECT_NEAR(norm(p), 1.0, 1e-12);
  }
}

TEST(Generators, BipyramidApicesHaveTheRequestedValence) {
  for (const int k : {3, 4, 7, 8, 50, 200, 257, 1000}) {
    const TriangleSoup soup = bipyramid(k);
    EXPECT_TRUE(validate(soup).valid) << k;
    const auto histogram = brute_force_counts(soup).valence_histogram;
    if (k == 4) {
      EXPECT_EQ(histogram, (std::map<int, int>{{4, 6}}));
    } else {
      EXPECT_EQ(histogram, (std::map<int, int>{{4, k}, {k, 2}})) << k;
    }
  }
}

TEST(Generators, BaseSurfacesHaveTheirGenusAndFaceCounts) {
  for (const int n : {1, 2, 5}) {
    const TriangleSoup soup = ellipsoid(n);
    EXPECT_TRUE(validate(soup).valid);
    EXPECT_EQ(soup.triangles.size(), static_cast<std::size_t>(8 * n * n));
    EXPECT_EQ(first_self_intersection(soup), std::nullopt);
    EXPECT_EQ(brute_force_counts(soup).components.at(0).euler_characteristic(), 2);
  }
  for (const auto& [m, n] : {std::pair{3, 3}, std::pair{4, 3}, std::pair{12, 7}}) {
    const TriangleSoup soup = torus(m, n);
    EXPECT_TRUE(validate(soup).valid);
    EXPECT_EQ(soup.triangles.size(), static_cast<std::size_t>(2 * m * n));
    EXPECT_EQ(first_self_intersection(soup), std::nullopt);
    EXPECT_EQ(brute_force_counts(soup).components.at(0).euler_characteristic(), 0);
  }
  for (int genus = 0; genus <= 12; ++genus) {
    for (const int resolution : {1, 2, 3}) {
      const TriangleSoup soup = pretzel(genus, resolution);
      EXPECT_TRUE(validate(soup).valid) << genus << " " << resolution;
      EXPECT_GT(worst_quality(soup), 0.0);
      EXPECT_FALSE(has_coincident_positions(soup));
      EXPECT_EQ(first_self_intersection(soup), std::nullopt);
      const auto counts = brute_force_counts(soup);
      ASSERT_EQ(counts.components.size(), 1u);
      EXPECT_EQ(counts.components[0].euler_characteristic(), 2 - 2 * genus) << genus << " " << resolution;
    }
  }
}

TEST(Generators, DisjointUnionOffsetsIndicesAndPositions) {
  const TriangleSoup a = tetrahedron();
  const TriangleSoup u = disjoint_union(a, octahedron(), {5, 0, 0});
  ASSERT_EQ(u.positions.size(), 10u);
  ASSERT_EQ(u.triangles.size(), 12u);
  EXPECT_EQ(u.triangles[4], (Triangle{octahedron().triangles[0][0] + 4, octahedron().triangles[0][1] + 4,
                                      octahedron().triangles[0][2] + 4}));
  EXPECT_EQ(u.positions[4], (octahedron().positions[0] + Vec3{5, 0, 0}));
  EXPECT_EQ(brute_force_counts(u).components.size(), 2u);
}

}  // namespace
}  // namespace mesh567::verify
