// compute_stats() against an independent brute-force count on generated meshes, against closed-form area
// and volume on known solids, and against the exact effect of power-of-two scaling, translation and
// reversal on area and volume.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "core/mesh_stats.hpp"
#include "verify/support/brute_force_counts.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::verify {
namespace {

RC_GTEST_PROP(MeshStats, AgreesWithABruteForceCount, ()) {
  const TriangleSoup soup = *any_mesh();
  const MeshStats stats = compute_stats(soup);
  const BruteForceCounts counts = brute_force_counts(soup);
  RC_ASSERT(stats.valid);
  RC_ASSERT(stats.problems.empty());
  RC_ASSERT(stats.vertices == soup.positions.size());
  RC_ASSERT(static_cast<long>(stats.vertices) == counts.referenced_vertices);
  RC_ASSERT(static_cast<long>(stats.edges) == counts.edges);
  RC_ASSERT(static_cast<long>(stats.faces) == counts.faces);
  RC_ASSERT(stats.components == counts.components.size());
  long chi = 0;
  long genus = 0;
  for (std::size_t c = 0; c < counts.components.size(); ++c) {
    const long component_chi = counts.components[c].euler_characteristic();
    RC_ASSERT(component_chi % 2 == 0);
    RC_ASSERT(stats.genus_per_component[c] == (2 - component_chi) / 2);
    chi += component_chi;
    genus += (2 - component_chi) / 2;
  }
  RC_ASSERT(stats.euler_characteristic == chi);
  RC_ASSERT(stats.genus == genus);
  std::map<int, std::size_t> histogram;
  for (const auto& [d, n] : counts.valence_histogram) histogram[d] = static_cast<std::size_t>(n);
  RC_ASSERT(stats.valence == histogram);
  RC_ASSERT(stats.min_valence == histogram.begin()->first);
  RC_ASSERT(stats.max_valence == histogram.rbegin()->first);
  const std::size_t regular = histogram[5] + histogram[6] + histogram[7];
  RC_ASSERT(stats.share_567 == static_cast<double>(regular) / static_cast<double>(soup.positions.size()));
}

RC_GTEST_PROP(MeshStats, ClosedManifoldCountsObeyTheHandshakeLemmas, ()) {
  const MeshStats stats = compute_stats(*any_mesh());
  std::size_t valence_sum = 0;
  for (const auto& [d, n] : stats.valence) valence_sum += static_cast<std::size_t>(d) * n;
  RC_ASSERT(valence_sum == 2 * stats.edges);
  RC_ASSERT(3 * stats.faces == 2 * stats.edges);
  RC_ASSERT(stats.euler_characteristic ==
            static_cast<long>(stats.vertices) - static_cast<long>(stats.edges) + static_cast<long>(stats.faces));
}

RC_GTEST_PROP(MeshStats, VolumeMatchesPerComponentVolumesAndIsPositive, ()) {
  const TriangleSoup soup = *any_mesh();
  const std::vector<double> volumes = brute_force_component_volumes(soup);
  const double expected = std::accumulate(volumes.begin(), volumes.end(), 0.0);
  const MeshStats stats = compute_stats(soup);
  RC_ASSERT(std::abs(stats.volume - expected) <= 1e-12 * std::abs(expected));
  RC_ASSERT(stats.volume > 0.0);
}

RC_GTEST_PROP(MeshStats, DoublingScalesAreaAndVolumeExactly, ()) {
  TriangleSoup soup = *any_mesh();
  const MeshStats before = compute_stats(soup);
  for (Vec3& p : soup.positions) p = 2.0 * p;
  const MeshStats after = compute_stats(soup);
  RC_ASSERT(after.area == 4.0 * before.area);
  RC_ASSERT(after.volume == 8.0 * before.volume);
  RC_ASSERT(after.bbox_diagonal == 2.0 * before.bbox_diagonal);
}

RC_GTEST_PROP(MeshStats, VolumeOfAClosedMeshIgnoresTranslationAndFlipsWithOrientation, ()) {
  TriangleSoup soup = *any_mesh();
  const MeshStats before = compute_stats(soup);
  const Vec3 offset{*rc::gen::inRange(-50, 50) * 0.1, *rc::gen::inRange(-50, 50) * 0.1, *rc::gen::inRange(-50, 50) * 0.1};
  for (Vec3& p : soup.positions) p = p + offset;
  const MeshStats moved = compute_stats(soup);
  const double tolerance = 1e-9 * (before.area * (norm(offset) + before.bbox_diagonal));
  RC_ASSERT(std::abs(moved.volume - before.volume) <= tolerance);
  for (Triangle& t : soup.triangles) std::swap(t[1], t[2]);
  RC_ASSERT(compute_stats(soup).volume == -moved.volume);
}

TEST(MeshStats, PlatonicSolidsHaveTheirClosedFormAreaAndVolume) {
  const MeshStats octa = compute_stats(octahedron());
  EXPECT_NEAR(octa.area, 4.0 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(octa.volume, 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(octa.bbox_diagonal, 2.0 * std::sqrt(3.0), 1e-12);

  const double a = 2.0 * std::sqrt(2.0 / 3.0);  // edge of the tetrahedron of circumradius 1
  const MeshStats tetra = compute_stats(tetrahedron());
  EXPECT_NEAR(tetra.area, std::sqrt(3.0) * a * a, 1e-12);
  EXPECT_NEAR(tetra.volume, a * a * a / (6.0 * std::sqrt(2.0)), 1e-12);

  const double b = 2.0 / std::sqrt(1.0 + std::numbers::phi * std::numbers::phi);
  const MeshStats ico = compute_stats(icosahedron());
  EXPECT_NEAR(ico.area, 5.0 * std::sqrt(3.0) * b * b, 1e-12);
  EXPECT_NEAR(ico.volume, 5.0 * (3.0 + std::sqrt(5.0)) / 12.0 * b * b * b, 1e-12);
  EXPECT_EQ(ico.valence, (std::map<int, std::size_t>{{5, 12}}));
  EXPECT_EQ(ico.share_567, 1.0);
}

TEST(MeshStats, BipyramidHasTheAreaAndVolumeOfTwoPyramids) {
  for (const int k : {3, 8, 200}) {
    const double angle = 2.0 * std::numbers::pi / k;
    const double base = 2.0 * std::sin(angle / 2.0);        // ring edge
    const double slant = std::sqrt(1.0 + std::pow(std::cos(angle / 2.0), 2));  // apex to ring-edge midpoint
    const MeshStats stats = compute_stats(bipyramid(k));
    EXPECT_NEAR(stats.area, 2.0 * k * 0.5 * base * slant, 1e-12 * k);
    EXPECT_NEAR(stats.volume, 2.0 / 3.0 * (0.5 * k * std::sin(angle)), 1e-12 * k);
    EXPECT_EQ(stats.genus, 0);
    EXPECT_EQ(stats.max_valence, k == 3 ? 4 : k);
  }
}

TEST(MeshStats, GenusPerComponentOfSeveralComponents) {
  const TriangleSoup soup = disjoint_union(disjoint_union(pretzel(2, 1), torus(6, 4), {20, 0, 0}), ellipsoid(2), {0, 20, 0});
  const MeshStats stats = compute_stats(soup);
  EXPECT_TRUE(stats.valid);
  EXPECT_EQ(stats.components, 3u);
  EXPECT_EQ(stats.genus_per_component, (std::vector<long>{2, 1, 0}));
  EXPECT_EQ(stats.genus, 3);
  EXPECT_EQ(stats.euler_characteristic, -2 + 0 + 2);
}

TEST(MeshStats, InvalidSoupsReportWhatTheyCan) {
  //   2          faces: 0 (0, 1, 2) fine, 1 (0, 1, 9) out of range, 2 (3, 3, 1) repeats 3;
  //   | \        vertex 4 is unreferenced.
  //   0--1--3
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {5, 5, 5}};
  soup.triangles = {{0, 1, 2}, {0, 1, 9}, {3, 3, 1}};
  const MeshStats stats = compute_stats(soup);
  EXPECT_FALSE(stats.valid);
  EXPECT_EQ(stats.problems.size(), 3u);  // out of range, repeated vertex, boundary
  EXPECT_EQ(stats.vertices, 5u);
  EXPECT_EQ(stats.faces, 3u);
  EXPECT_EQ(stats.edges, 3u);
  EXPECT_EQ(stats.components, 1u);
  EXPECT_EQ(stats.euler_characteristic, 1);
  EXPECT_EQ(stats.valence, (std::map<int, std::size_t>{{2, 3}}));
  EXPECT_DOUBLE_EQ(stats.area, 0.5);
  EXPECT_DOUBLE_EQ(stats.bbox_diagonal, std::sqrt(2.0));
  EXPECT_EQ(compute_stats(TriangleSoup{}).problems, std::vector<std::string>{"empty mesh: no faces"});
}

TEST(MeshStats, JsonHasExactlyTheDocumentedKeys) {
  const MeshStats stats = compute_stats(bipyramid(9));
  const nlohmann::json json = to_json(stats);
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.items()) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  std::vector<std::string> expected{"vertices", "edges", "faces", "components", "euler_characteristic", "genus",
                                    "genus_per_component", "valence", "min_valence", "max_valence", "share_567",
                                    "bbox_diagonal", "area", "volume", "valid", "problems"};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(json["vertices"], 11);
  EXPECT_EQ(json["edges"], 27);
  EXPECT_EQ(json["faces"], 18);
  EXPECT_EQ(json["genus_per_component"], nlohmann::json::array({0}));
  EXPECT_EQ(json["valence"], (nlohmann::json{{"4", 9}, {"9", 2}}));
  EXPECT_EQ(json["min_valence"], 4);
  EXPECT_EQ(json["max_valence"], 9);
  EXPECT_EQ(json["share_567"], 0.0);
  EXPECT_EQ(json["valid"], true);
  EXPECT_EQ(json["problems"], nlohmann::json::array());
  EXPECT_EQ(json["volume"].get<double>(), stats.volume);
}

TEST(MeshStats, TextIsOneAlignedRowPerQuantity) {
  const std::string text = to_text(compute_stats(icosahedron()));
  EXPECT_NE(text.find("vertices              12\n"), std::string::npos) << text;
  EXPECT_NE(text.find("valence               5:12\n"), std::string::npos) << text;
  EXPECT_NE(text.find("share 5-6-7           100.00%\n"), std::string::npos) << text;
  EXPECT_NE(text.find("valid                 yes\n"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace mesh567::verify
