// triangle_quality: closed-form angles and aspect ratios of known triangles, the threshold shares, the
// degenerate case, and inverted-face detection (exactly the flipped faces of a generated mesh, none of a
// fine sphere against a coarse one, all of it once reversed).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/metrics/triangle_quality.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::verify {
namespace {

using metrics::TriangleBvh;
using metrics::TriangleQuality;
using metrics::triangle_quality;

TriangleSoup one_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  TriangleSoup soup;
  soup.positions = {a, b, c};
  soup.triangles = {{0, 1, 2}};
  return soup;
}

// The isosceles triangle with apex angle `apex_deg` at the origin and unit legs.
TriangleSoup isosceles(double apex_deg) {
  const double half = apex_deg * std::numbers::pi / 360.0;
  return one_triangle({0, 0, 0}, {std::cos(half), -std::sin(half), 0}, {std::cos(half), std::sin(half), 0});
}

TriangleSoup concatenated(const std::vector<TriangleSoup>& parts) {
  TriangleSoup soup;
  for (const TriangleSoup& part : parts) soup = disjoint_union(soup, part, {0, 0, 0});
  return soup;
}

TEST(TriangleQuality, EquilateralTriangleIsPerfect) {
  //     2
  //    / \      side 2, in the plane z = 1
  //   0---1
  const TriangleQuality q = triangle_quality(one_triangle({0, 0, 1}, {2, 0, 1}, {1, std::sqrt(3.0), 1}));
  EXPECT_EQ(q.faces, 1u);
  EXPECT_NEAR(q.min_angle_deg, 60.0, 1e-12);
  EXPECT_NEAR(q.mean_min_angle_deg, 60.0, 1e-12);
  EXPECT_NEAR(q.max_aspect_ratio, 1.0, 1e-12);
  EXPECT_NEAR(q.mean_aspect_ratio, 1.0, 1e-12);
  EXPECT_EQ(q.share_below_10deg, 0.0);
  EXPECT_EQ(q.share_below_20deg, 0.0);
  EXPECT_FALSE(q.inverted_faces.has_value());
}

TEST(TriangleQuality, ThreeFourFiveRightTriangle) {
  //   2
  //   |  .        legs 4 (along x) and 3 (along y), hypotenuse 5
  //   0------1
  // Smallest angle atan(3/4) = 36.87 degrees; inradius (3 + 4 - 5) / 2 = 1, so the aspect ratio is
  // 5 / (2 sqrt(3)) = 1.443.
  const TriangleQuality q = triangle_quality(one_triangle({0, 0, 0}, {4, 0, 0}, {0, 3, 0}));
  EXPECT_NEAR(q.min_angle_deg, std::atan(0.75) * 180.0 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(q.max_aspect_ratio, 5.0 / (2.0 * std::sqrt(3.0)), 1e-12);
}

TEST(TriangleQuality, SharesAndMeansCountFacesByTheirSmallestAngle) {
  // Smallest angles 5, 15, 30 and 60 degrees (apex angles of unit-leg isosceles triangles; the 60-degree
  // one is equilateral): one of four below 10, two below 20, mean 27.5.
  const TriangleQuality q = triangle_quality(concatenated({isosceles(5), isosceles(15), isosceles(30), isosceles(60)}));
  EXPECT_EQ(q.faces, 4u);
  EXPECT_NEAR(q.min_angle_deg, 5.0, 1e-12);
  EXPECT_NEAR(q.mean_min_angle_deg, 27.5, 1e-12);
  EXPECT_EQ(q.share_below_10deg, 0.25);
  EXPECT_EQ(q.share_below_20deg, 0.5);
  // The 5-degree sliver has the largest ratio: longest edge 1, perimeter 2 + 2 sin(2.5), area sin(5) / 2.
  const double s = std::sin(2.5 * std::numbers::pi / 180.0);
  const double area = std::sin(5.0 * std::numbers::pi / 180.0) / 2.0;
  EXPECT_NEAR(q.max_aspect_ratio, (2.0 + 2.0 * s) / (4.0 * std::sqrt(3.0) * area), 1e-9);
}

TEST(TriangleQuality, ZeroAreaFaceHasZeroAngleAndInfiniteAspect) {
  // Three collinear corners: 0---2---1.
  const TriangleQuality q = triangle_quality(one_triangle({0, 0, 0}, {2, 0, 0}, {1, 0, 0}));
  EXPECT_EQ(q.min_angle_deg, 0.0);
  EXPECT_EQ(q.share_below_10deg, 1.0);
  EXPECT_TRUE(std::isinf(q.max_aspect_ratio));
  const nlohmann::json j = to_json(q);
  EXPECT_TRUE(j["max_aspect_ratio"].is_null());
  EXPECT_TRUE(j["inverted_faces"].is_null());
}

TEST(TriangleQuality, OneFlippedFaceOfTheIcosahedron) {
  const TriangleSoup reference = icosahedron();
  const TriangleBvh bvh(reference);
  EXPECT_EQ(triangle_quality(reference, bvh).inverted_faces, 0u);
  TriangleSoup flipped = reference;
  std::swap(flipped.triangles[7][1], flipped.triangles[7][2]);
  const TriangleQuality q = triangle_quality(flipped, bvh);
  EXPECT_EQ(q.inverted_faces, 1u);
  EXPECT_EQ(to_json(q)["inverted_faces"].get<std::uint64_t>(), 1u);
}

// Against itself, each face's centroid is nearest to that very face (the mesh is embedded), so the count
// is exactly the number of faces whose orientation was reversed.
RC_GTEST_PROP(TriangleQuality, CountsExactlyTheFlippedFaces, ()) {
  const TriangleSoup reference = *closed_mesh();
  const auto flips = *rc::gen::container<std::set<std::size_t>>(
      rc::gen::inRange<std::size_t>(0, reference.triangles.size()));
  TriangleSoup mesh = reference;
  for (const std::size_t f : flips) std::swap(mesh.triangles[f][0], mesh.triangles[f][1]);
  RC_ASSERT(triangle_quality(mesh, TriangleBvh(reference)).inverted_faces == flips.size());
}

TEST(TriangleQuality, FineEllipsoidAgainstCoarseReference) {
  // The ellipsoid generator at two resolutions: every fine face lies over a coarse face of the same
  // orientation; reversing the fine mesh inverts all of it.
  const TriangleBvh coarse(ellipsoid(2));
  TriangleSoup fine = ellipsoid(12);
  EXPECT_EQ(triangle_quality(fine, coarse).inverted_faces, 0u);
  for (Triangle& t : fine.triangles) std::swap(t[1], t[2]);
  EXPECT_EQ(triangle_quality(fine, coarse).inverted_faces, fine.triangles.size());
}

TEST(TriangleQuality, RejectsUnmeasurableMeshes) {
  EXPECT_THROW(triangle_quality(TriangleSoup{}), std::invalid_argument);
}

}  // namespace
}  // namespace mesh567::verify
