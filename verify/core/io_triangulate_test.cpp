// Ear clipping: the triangles of a simple polygon tile it exactly, keep its orientation, and a polygon
// without ears is refused.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/io/triangulate_polygon.hpp"

namespace mesh567 {
namespace {

std::vector<VertexIndex> iota_corners(std::size_t n) {
  std::vector<VertexIndex> corners(n);
  for (std::size_t i = 0; i < n; ++i) {
    corners[i] = static_cast<VertexIndex>(i);
  }
  return corners;
}

//! Twice the signed area about +z.
double area_z(const Vec3& a, const Vec3& b, const Vec3& c) { return cross(b - a, c - a).z; }

TEST(TriangulatePolygon, ConcaveArrowInATiltedPlane) {
  // An arrow head, counter-clockwise and concave at 2, drawn in z = 0 and then rotated about the x axis so
  // that its plane is no coordinate plane (its normal becomes (0, -0.8, 0.6)):
  //   1
  //   |  .
  //   |   2 --- 0
  //   |  .
  //   3
  const std::vector<Vec3> flat = {{3, 0, 0}, {0, 2, 0}, {1, 0, 0}, {0, -2, 0}};
  std::vector<Vec3> tilted;
  for (const Vec3& p : flat) {
    tilted.push_back({p.x, p.y * 0.6, p.y * 0.8});
  }
  std::vector<Triangle> triangles;
  ASSERT_TRUE(triangulate_polygon(tilted, iota_corners(4), triangles));
  ASSERT_EQ(triangles.size(), 2U);
  const Vec3 normal = {0, -0.8, 0.6};
  for (const Triangle& t : triangles) {
    EXPECT_GT(dot(cross(tilted[t[1]] - tilted[t[0]], tilted[t[2]] - tilted[t[0]]), normal), 0.0);
  }
  // The only valid diagonal is 0-2 (1-3 runs outside), so the reflex corner 2 is in both triangles.
  EXPECT_TRUE(std::ranges::count(triangles[0], 2U) == 1 && std::ranges::count(triangles[1], 2U) == 1);
}

TEST(TriangulatePolygon, RefusesDegenerateAndSelfOverlappingPolygons) {
  std::vector<Triangle> triangles = {{7, 7, 7}};
  const std::vector<Vec3> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  EXPECT_FALSE(triangulate_polygon(line, iota_corners(4), triangles));
  const std::vector<Vec3> bow_tie = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_FALSE(triangulate_polygon(bow_tie, iota_corners(4), triangles));
  EXPECT_EQ(triangles, (std::vector<Triangle>{{7, 7, 7}})) << "a refusal must leave the output as it was";
}

// Every corner of a convex polygon is an ear and none is reflex, so ear tests cost nothing: 100,000
// corners (a 4 MB OBJ face) must triangulate as quickly as they read.
TEST(TriangulatePolygon, HundredThousandCornerConvexPolygon) {
  constexpr std::size_t n = 100'000;
  std::vector<Vec3> points;
  double polygon_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    points.push_back({1000.0 * std::cos(angle), 1000.0 * std::sin(angle), 0.0});
  }
  for (std::size_t i = 0; i < n; ++i) {
    polygon_area += area_z({0, 0, 0}, points[i], points[(i + 1) % n]);
  }
  std::vector<Triangle> triangles;
  ASSERT_TRUE(triangulate_polygon(points, iota_corners(n), triangles));
  ASSERT_EQ(triangles.size(), n - 2);
  double total = 0.0;
  std::vector<int> uses(n, 0);
  for (const Triangle& t : triangles) {
    ASSERT_TRUE(t[0] < n && t[1] < n && t[2] < n && t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
    total += area_z(points[t[0]], points[t[1]], points[t[2]]);
    for (const VertexIndex corner : t) ++uses[corner];
  }
  EXPECT_NEAR(total, polygon_area, 1e-9 * polygon_area);
  EXPECT_TRUE(std::ranges::all_of(uses, [](int u) { return u >= 1; })) << "every corner is in a triangle";
}

// Star-shaped polygons with random radii: always simple, often concave. Their triangles must number n - 2,
// all be counter-clockwise, use only polygon corners, and cover exactly the polygon's area.
RC_GTEST_PROP(TriangulatePolygon, StarPolygonsAreTiledExactly, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(3, 40);
  std::vector<Vec3> points;
  double polygon_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    const double radius = 1.0 + *rc::gen::inRange(0, 100) / 25.0;
    points.push_back({radius * std::cos(angle), radius * std::sin(angle), 0.0});
  }
  for (std::size_t i = 0; i < n; ++i) {
    polygon_area += area_z({0, 0, 0}, points[i], points[(i + 1) % n]);
  }
  std::vector<Triangle> triangles;
  RC_ASSERT(triangulate_polygon(points, iota_corners(n), triangles));
  RC_ASSERT(triangles.size() == n - 2);
  double total = 0.0;
  for (const Triangle& t : triangles) {
    const double a = area_z(points[t[0]], points[t[1]], points[t[2]]);
    RC_ASSERT(a > 0.0);
    total += a;
  }
  RC_ASSERT(std::abs(total - polygon_area) <= 1e-9 * polygon_area);
}

}  // namespace
}  // namespace mesh567
