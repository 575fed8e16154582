// sample_surface: the stated sample counts (area-proportional squares with a minimum, edge and vertex
// points), weights that integrate linear functions exactly (the midpoint rule on equal sub-triangles), and
// every sample on its own surface.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include "core/mesh_stats.hpp"
#include "core/metrics/surface_sampling.hpp"
#include "core/metrics/triangle_bvh.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::verify {
namespace {

using metrics::SamplingOptions;
using metrics::SurfaceSamples;
using metrics::sample_surface;

double area_of(const TriangleSoup& soup, const Triangle& t) {
  const Vec3& a = soup.positions[t[0]];
  return 0.5 * norm(cross(soup.positions[t[1]] - a, soup.positions[t[2]] - a));
}

TEST(SurfaceSampling, OneTriangleAtMinimumResolution) {
  // A single right triangle; the budget is below one sample, so r = 1: its centroid, the three edge
  // midpoints and the three corners.
  //
  //   2
  //   | \    (0, 0), (3, 0), (0, 3)
  //   0--1
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {3, 0, 0}, {0, 3, 0}};
  soup.triangles = {{0, 1, 2}};
  SamplingOptions options;
  options.face_sample_budget = 0;
  const SurfaceSamples s = sample_surface(soup, options);
  ASSERT_EQ(s.face_samples, 1u);
  ASSERT_EQ(s.edge_samples, 3u);
  ASSERT_EQ(s.vertex_samples, 3u);
  ASSERT_EQ(s.points.size(), 7u);
  EXPECT_EQ(s.points[0], (Vec3{1, 1, 0}));
  // Edges in (smaller, larger) vertex order: {0,1}, {0,2}, {1,2}.
  EXPECT_EQ(s.points[1], (Vec3{1.5, 0, 0}));
  EXPECT_EQ(s.points[2], (Vec3{0, 1.5, 0}));
  EXPECT_EQ(s.points[3], (Vec3{1.5, 1.5, 0}));
  EXPECT_EQ(s.points[4], soup.positions[0]);
  EXPECT_EQ(s.points[6], soup.positions[2]);
  EXPECT_EQ(s.weights[0], 4.5);
  for (std::size_t i = 1; i < 7; ++i) EXPECT_EQ(s.weights[i], 0.0);
  EXPECT_EQ(s.area, 4.5);
}

TEST(SurfaceSampling, ResolutionFollowsAreaAndEdgesFollowTheFinerFace) {
  // Two triangles sharing edge {1, 2}, areas 1/2 and 2 (total 5/2). With a budget of 500 the resolutions
  // are round(sqrt(500 / 5)) = 10 and round(sqrt(400)) = 20: 100 and 400 face samples. The shared edge
  // takes the finer one's 19 grid points; edges {0,1}, {0,2} get 9, edges {1,3}, {2,3} get 19.
  //
  //   2-----------------3      (3 = (4, 1))
  //   | \       _ _ - '
  //   0--1 - '
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {4, 1, 0}};
  soup.triangles = {{0, 1, 2}, {1, 3, 2}};
  ASSERT_DOUBLE_EQ(area_of(soup, soup.triangles[0]), 0.5);
  ASSERT_DOUBLE_EQ(area_of(soup, soup.triangles[1]), 2.0);
  SamplingOptions options;
  options.face_sample_budget = 500;
  const SurfaceSamples s = sample_surface(soup, options);
  EXPECT_EQ(s.face_samples, 100u + 400u);
  EXPECT_EQ(s.edge_samples, 9u + 9u + 19u + 19u + 19u);
  EXPECT_EQ(s.vertex_samples, 4u);
}

TEST(SurfaceSampling, MinimumPerTriangleRoundsUpToASquare) {
  const TriangleSoup soup = icosahedron();
  SamplingOptions options;
  options.face_sample_budget = 0;
  options.min_samples_per_triangle = 5;
  options.min_samples_per_edge = 4;
  const SurfaceSamples s = sample_surface(soup, options);
  EXPECT_EQ(s.face_samples, 20u * 9u);
  // r = 3 gives 2 interior grid points per edge, fewer than the minimum of 4.
  EXPECT_EQ(s.edge_samples, 30u * 4u);
  EXPECT_EQ(s.vertex_samples, 12u);
}

// The sub-triangles have equal areas and each sample is a centroid, so the weighted samples integrate
// every linear function exactly: in particular the area and the first moments of the surface.
RC_GTEST_PROP(SurfaceSampling, WeightsIntegrateLinearFunctionsExactly, ()) {
  const TriangleSoup soup = *any_mesh();
  SamplingOptions options;
  options.face_sample_budget = *rc::gen::inRange<std::uint64_t>(0, 20000);
  options.min_samples_per_triangle = *rc::gen::inRange<std::uint32_t>(1, 10);
  const SurfaceSamples s = sample_surface(soup, options);
  double area = 0.0;
  Vec3 moment;
  for (const Triangle& t : soup.triangles) {
    const double a = area_of(soup, t);
    area += a;
    moment += (a / 3.0) * (soup.positions[t[0]] + soup.positions[t[1]] + soup.positions[t[2]]);
  }
  double weight_sum = 0.0;
  Vec3 sampled_moment;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    weight_sum += s.weights[i];
    sampled_moment += s.weights[i] * s.points[i];
  }
  double scale = 1.0;
  for (const Vec3& p : soup.positions) scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  const double tolerance = 1e-9 * area;
  RC_ASSERT(std::abs(s.area - area) <= tolerance);
  RC_ASSERT(std::abs(weight_sum - area) <= tolerance);
  RC_ASSERT(norm(sampled_moment - moment) <= scale * tolerance);
  RC_ASSERT(s.face_samples >= soup.triangles.size());
}

RC_GTEST_PROP(SurfaceSampling, EverySampleLiesOnTheSurface, ()) {
  const TriangleSoup soup = *any_mesh();
  SamplingOptions options;
  options.face_sample_budget = 3000;
  const SurfaceSamples s = sample_surface(soup, options);
  RC_ASSERT(s.points.size() == s.face_samples + s.edge_samples + s.vertex_samples);
  std::set<std::pair<VertexIndex, VertexIndex>> edges;
  for (const Triangle& t : soup.triangles) {
    for (std::size_t k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  }
  RC_ASSERT(s.edge_samples >= edges.size());
  RC_ASSERT(s.vertex_samples == soup.positions.size());
  const metrics::TriangleBvh bvh(soup);
  // Rounding scales with the mesh: a sample is off its triangle by a few ulps of the coordinates.
  const double tolerance = 1e-12 * compute_stats(soup).bbox_diagonal;
  for (const Vec3& p : s.points) RC_ASSERT(bvh.nearest(p).distance <= tolerance);
}

TEST(SurfaceSampling, RejectsUnmeasurableSoups) {
  EXPECT_THROW(sample_surface(TriangleSoup{}), std::invalid_argument);
}

}  // namespace
}  // namespace mesh567::verify
