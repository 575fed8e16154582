// TriangleBvh::nearest against a brute-force scan over every triangle, which it must match exactly
// (triangle, point and squared distance), for random points around generated meshes and for points on
// their vertices and edges, where several triangles tie; plus its preconditions.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "core/metrics/triangle_bvh.hpp"
#include "core/numeric/closest_point.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::verify {
namespace {

using metrics::NearestTriangle;
using metrics::TriangleBvh;

std::array<Vec3, 3> canonical(const TriangleSoup& soup, const Triangle& t) {
  std::size_t first = 0;
  for (std::size_t k = 1; k < 3; ++k) {
    if (t[k] < t[first]) first = k;
  }
  return {soup.positions[t[first]], soup.positions[t[(first + 1) % 3]], soup.positions[t[(first + 2) % 3]]};
}

NearestTriangle brute_force_nearest(const TriangleSoup& soup, const Vec3& p) {
  NearestTriangle best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const std::array<Vec3, 3> c = canonical(soup, soup.triangles[f]);
    const Vec3 q = numeric::closest_point_on_triangle(p, c[0], c[1], c[2]);
    const double d2 = squared_norm(p - q);
    // A tie goes to the smaller sorted corner triple, then to the earlier triangle.
    const auto key = [&](std::size_t g) {
      Triangle t = soup.triangles[g];
      std::sort(t.begin(), t.end());
      return t;
    };
    if (d2 < best.squared_distance ||
        (d2 == best.squared_distance && std::pair(key(f), f) < std::pair(key(best.triangle), std::size_t{best.triangle}))) {
      best = {static_cast<std::uint32_t>(f), q, d2, 0.0};
    }
  }
  best.distance = std::sqrt(best.squared_distance);
  return best;
}

void assert_same(const NearestTriangle& got, const NearestTriangle& want) {
  RC_ASSERT(got.triangle == want.triangle);
  RC_ASSERT(got.squared_distance == want.squared_distance);
  RC_ASSERT(got.distance == want.distance);
  RC_ASSERT(got.point == want.point);
}

// A point drawn uniformly (on a grid of 2^20 steps per axis) in the mesh's bounding box grown by half its
// size on every side, so that both inside and outside points occur.
Vec3 random_point_around(const TriangleSoup& soup) {
  Vec3 lo = soup.positions.front();
  Vec3 hi = lo;
  for (const Vec3& p : soup.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const Vec3 size = hi - lo;
  const auto along = [](double low, double extent) {
    const double t = static_cast<double>(*rc::gen::inRange(0, 1 << 20)) / static_cast<double>(1 << 20);
    return low - 0.5 * extent + 2.0 * extent * t;
  };
  return {along(lo.x, size.x), along(lo.y, size.y), along(lo.z, size.z)};
}

RC_GTEST_PROP(TriangleBvh, NearestMatchesBruteForceAroundAnyMesh, ()) {
  const TriangleSoup soup = *any_mesh();
  const TriangleBvh bvh(soup);
  RC_ASSERT(bvh.triangle_count() == soup.triangles.size());
  for (int i = 0; i < 40; ++i) {
    const Vec3 p = random_point_around(soup);
    assert_same(bvh.nearest(p), brute_force_nearest(soup, p));
  }
}

// On a vertex or an edge every incident triangle is at (nearly) zero distance: the tie-break by sorted
// corners must survive the pruning.
RC_GTEST_PROP(TriangleBvh, NearestMatchesBruteForceOnVerticesAndEdges, ()) {
  const TriangleSoup soup = *closed_mesh();
  const TriangleBvh bvh(soup);
  for (int i = 0; i < 40; ++i) {
    const Triangle& t = soup.triangles[*rc::gen::inRange<std::size_t>(0, soup.triangles.size())];
    const int k = *rc::gen::inRange(0, 3);
    const Vec3& a = soup.positions[t[static_cast<std::size_t>(k)]];
    const Vec3& b = soup.positions[t[static_cast<std::size_t>((k + 1) % 3)]];
    const Vec3 on_edge = a + (static_cast<double>(*rc::gen::inRange(1, 64)) / 64.0) * (b - a);
    assert_same(bvh.nearest(a), brute_force_nearest(soup, a));
    assert_same(bvh.nearest(on_edge), brute_force_nearest(soup, on_edge));
  }
}

TEST(TriangleBvh, CornersAreInCanonicalOrder) {
  // Triangle 0 lists its corners as 2, 0, 1: canonical order starts at vertex 0 and keeps orientation.
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  soup.triangles = {{2, 0, 1}};
  const TriangleBvh bvh(soup);
  const std::array<Vec3, 3> c = bvh.corners(0);
  EXPECT_EQ(c[0], soup.positions[0]);
  EXPECT_EQ(c[1], soup.positions[1]);
  EXPECT_EQ(c[2], soup.positions[2]);
}

TEST(TriangleBvh, CopiesOfOneTriangleTieToTheFirst) {
  // 100 identical triangles have identical centroids: the build must still terminate, and every query
  // must answer triangle 0.
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  soup.triangles.assign(100, {0, 1, 2});
  const TriangleBvh bvh(soup);
  for (const Vec3& p : {Vec3{0.2, 0.2, 1.0}, Vec3{5, 5, 5}, Vec3{0, 0, 0}, Vec3{-1, 0.5, 0}}) {
    EXPECT_EQ(bvh.nearest(p).triangle, 0u);
  }
  const NearestTriangle above = bvh.nearest({0.25, 0.25, 2.0});
  EXPECT_EQ(above.point, (Vec3{0.25, 0.25, 0.0}));
  EXPECT_EQ(above.distance, 2.0);
}

TEST(TriangleBvh, RejectsUnmeasurableSoups) {
  EXPECT_THROW(TriangleBvh(TriangleSoup{}), std::invalid_argument);
  TriangleSoup out_of_range;
  out_of_range.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  out_of_range.triangles = {{0, 1, 3}};
  EXPECT_THROW(TriangleBvh{out_of_range}, std::invalid_argument);
  TriangleSoup not_finite = out_of_range;
  not_finite.triangles = {{0, 1, 2}};
  not_finite.positions[2].z = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TriangleBvh{not_finite}, std::invalid_argument);
}

}  // namespace
}  // namespace mesh567::verify
