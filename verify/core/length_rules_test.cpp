// Enhancement's length pass, its mesh-free rules (core/phases/length_rules.hpp, ALGORITHM.md 5.5.0), by
// known answers: the target length and the face band (the products rounded as doubles), the shape rule's
// 15 degrees, the valence rules of the split's flip and of a collapse with its spoke flip (a vertex in
// several roles counted once), the landed midpoint, the coverage test and the new faces' test
// (degenerate, upright, flat to what they replace) on a box whose top is the plane z = 1; and the input's
// area that the target comes from; the roles' table of 5.5.0 (which collapses a short edge tries and
// whether a long one may be split, for every pair of free, crease and fixed endpoints, on a crease edge of
// the mesh or not) against the table written out here, and the crease-edge test on a right angle, a flat
// pair, a degenerate face and at its threshold.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "core/numeric/face_geometry.hpp"
#include "core/numeric/star_landing.hpp"
#include "core/numeric/surface_normals.hpp"
#include "core/phases/input_surface.hpp"
#include "core/phases/inversion_check.hpp"
#include "core/phases/length_rules.hpp"
#include "verify/support/sharp_box.hpp"

namespace mesh567 {
namespace {

TEST(LengthRules, TargetIsTheEdgeOfAnEquilateralTriangleOfTheMeanFaceArea) {
  // 100 equilateral triangles of edge 2 have area 100 * sqrt(3).
  const LengthTargets t = length_targets(100.0 * std::sqrt(3.0), 100);
  EXPECT_DOUBLE_EQ(t.target, 2.0);
  EXPECT_EQ(t.shortest, 0.8 * t.target);
  EXPECT_EQ(t.longest, (4.0 / 3.0) * t.target);
}

TEST(LengthRules, FaceBandIsTheFloorOfTheDoubleProducts) {
  // 0.99 as a double is below 0.99, but 0.99 * 100 rounds to 99 exactly: the band's floor is of the
  // rounded product, not of the exact one (which is just below 99).
  EXPECT_EQ(length_targets(1.0, 100).min_faces, 99U);
  EXPECT_EQ(length_targets(1.0, 100).max_faces, 104U);
  EXPECT_EQ(length_targets(1.0, 250).min_faces, 247U);  // 247.5
  EXPECT_EQ(length_targets(1.0, 250).max_faces, 260U);
  EXPECT_EQ(length_targets(1.0, 20).min_faces, 19U);  // 19.8
  EXPECT_EQ(length_targets(1.0, 20).max_faces, 20U);  // 20.8
}

TEST(LengthRules, ShapeIsKeptAboveFifteenDegreesOrAboveTheSmallestAngleReplaced) {
  const double fifteen = std::cos(15.0 * std::numbers::pi / 180.0);
  // Every new angle at least 15 degrees: kept, whatever the old faces were.
  EXPECT_TRUE(keeps_shape(fifteen, 0.0));
  EXPECT_TRUE(keeps_shape(0.5, 0.9));
  // A smaller angle than 15 degrees only where the replaced faces had one at least as small.
  EXPECT_FALSE(keeps_shape(std::nextafter(fifteen, 1.0), 0.5));
  EXPECT_TRUE(keeps_shape(0.99, 0.99));
  EXPECT_FALSE(keeps_shape(0.995, 0.99));
}

TEST(LengthRules, SplitFlipTakesANeighbourFromAVertexOfSixOrMoreAndGivesToVerticesOfSixOrLess) {
  EXPECT_TRUE(split_flip_valences_allowed(6, 6, 6));
  EXPECT_TRUE(split_flip_valences_allowed(7, 5, 5));
  EXPECT_FALSE(split_flip_valences_allowed(5, 6, 6));  // e would end at 4
  EXPECT_FALSE(split_flip_valences_allowed(6, 7, 6));  // t would end at 8
  EXPECT_FALSE(split_flip_valences_allowed(6, 6, 7));  // z would end at 8
}

TEST(LengthRules, CollapseDeviationCountsEachVertexOnceWithItsChangesAdded) {
  EXPECT_EQ(final_valence_deviation({}), std::optional<long>(0));
  // A merged valence of 8 whose spoke flip takes one: 7.
  const std::array<ValenceChange, 1> merged{{{3, 8, -1}}};
  EXPECT_EQ(final_valence_deviation(merged), std::optional<long>(1));
  // Vertex 2 both loses one as a collapse's u and gains one as the flip's o1: 6 again; vertex 5 ends at 5.
  const std::array<ValenceChange, 3> roles{{{2, 6, -1}, {5, 6, -1}, {2, 6, +1}}};
  EXPECT_EQ(final_valence_deviation(roles), std::optional<long>(1));
  // Gaining twice takes 7 to 9, outside 5..7, though each change alone would end at 8 and 8.
  const std::array<ValenceChange, 2> twice{{{4, 7, +1}, {4, 7, +1}}};
  EXPECT_EQ(final_valence_deviation(twice), std::nullopt);
  const std::array<ValenceChange, 2> low{{{1, 6, 0}, {0, 5, -1}}};
  EXPECT_EQ(final_valence_deviation(low), std::nullopt);
}

// The box [0, 2] x [0, 2] x [0, 1], each side a grid of unit squares split into two triangles: its top is
// the plane z = 1, with vertex (1, 1, 1) in the middle, whose star lies in that plane.
TriangleSoup box() { return verify::sharp_box({0.0, 1.0, 2.0}, {0.0, 1.0, 2.0}, {0.0, 1.0}); }

VertexIndex vertex_at(const TriangleSoup& soup, const Vec3& p) {
  VertexIndex v = 0;
  while (soup.positions[v] != p) ++v;
  return v;
}

TEST(LengthRules, InputAreaIsTheSumOfTheTriangleAreas) {
  // 8 unit squares on top and bottom, 8 on the sides: 32 triangles of area 1/2, exact in binary.
  EXPECT_EQ(InputSurface(box(), 0.15).area(), 16.0);
}

TEST(LengthRules, MidpointLandsOnTheNearerOfTheTwoStars) {
  const TriangleSoup input = box();
  const InputSurface surface(input, 0.15);
  const Vec3 a{1.0, 1.0, 1.0}, b{2.0, 1.0, 1.0};
  const VertexIndex on_top = vertex_at(input, a);
  // The bottom corner's star is below the top: a correspondence there lands the midpoint (1.5, 1, 1)
  // farther away than the top's, so the other one is taken, whichever side it is on.
  const VertexIndex below = vertex_at(input, {0.0, 0.0, 0.0});
  const Vec3 midpoint{1.5, 1.0, 1.0};
  const numeric::StarLanding expected = numeric::land_on_star(surface.stars(), midpoint, on_top);
  ASSERT_EQ(expected.point, midpoint);
  for (const auto& landing : {land_midpoint(surface.stars(), a, below, b, on_top),
                              land_midpoint(surface.stars(), a, on_top, b, below)}) {
    EXPECT_EQ(landing.point, expected.point);
    EXPECT_EQ(landing.corner, expected.corner);
    EXPECT_EQ(landing.distance2, 0.0);
  }
}

TEST(LengthRules, CoveredWithinTheLimitOfOneFace) {
  const std::vector<Vec3> p{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {4.0, 0.0, 0.0}};
  const auto at = [&](VertexIndex v) { return p[v]; };
  const std::array<NewFace, 2> faces{NewFace{{3, 1, 2}, {}, 0}, NewFace{{0, 1, 2}, {}, 0}};
  // Half a unit above the second face (the first is farther): covered at 0.5, not at 0.25.
  EXPECT_TRUE(covered_by(Vec3{0.25, 0.25, 0.5}, faces, at, 0.5));
  EXPECT_FALSE(covered_by(Vec3{0.25, 0.25, 0.5}, faces, at, 0.25));
  EXPECT_FALSE(covered_by(Vec3{0.25, 0.25, 0.5}, std::span(faces).first(1), at, 0.5));
}

// Small faces in the top plane around its middle vertex m, seen from above (+z, the input's normal there):
//
//      c
//     / \      (a, b, c) counter-clockwise: upright; (a, c, b) reversed
//    a---b
TEST(LengthRules, NewFacesMustBeSoundUprightAndFlatToWhatTheyReplace) {
  const TriangleSoup input = box();
  const InputSurface surface(input, 0.15);
  const std::vector<Vec3> normals = numeric::vertex_normals(surface.stars());
  InversionCheck inversion(surface);
  const VertexIndex m = vertex_at(input, {1.0, 1.0, 1.0});
  std::vector<PlacedVertex> placed{{{0.9, 0.9, 1.0}, m}, {{1.1, 0.9, 1.0}, m}, {{1.0, 1.1, 1.0}, m},
                                   {{1.0, 0.9, 1.0}, m}, {{1.0, 1.1, 1.6}, m}, {{1.1, 1.1, 1.0}, m}};
  const auto at = [&](VertexIndex v) { return placed[v]; };
  const auto position = [&](VertexIndex v) { return placed[v].position; };
  const auto judge = [&](std::span<const NewFace> faces) { return judge_new_faces(faces, at, normals, inversion); };
  const std::array<Vec3, 3> up{Vec3{0.0, 0.0, 1.0}};

  const std::array<NewFace, 1> upright{NewFace{{0, 1, 2}, up, 1}};
  EXPECT_EQ(judge(upright), std::optional<double>(face_cosine(Triangle{0, 1, 2}, position)));
  const std::array<NewFace, 1> reversed{NewFace{{0, 2, 1}, up, 1}};
  EXPECT_EQ(judge(reversed), std::nullopt);
  const std::array<NewFace, 1> degenerate{NewFace{{0, 3, 1}, up, 1}};  // 3 is the midpoint of 0 and 1
  EXPECT_EQ(judge(degenerate), std::nullopt);
  // With c lifted to z = 1.6 the face still faces up and is not inverted, but its normal is 72 degrees
  // from the one it replaces (dot 0.32): refused only by the flatness test.
  const std::array<NewFace, 1> tilted{NewFace{{0, 1, 4}, up, 1}};
  EXPECT_LT(dot(face_normal(Triangle{0, 1, 4}, position), up[0]), kLengthPassFlatness);
  EXPECT_EQ(judge(tilted), std::nullopt);
  const std::array<NewFace, 1> tilted_replacing_nothing{NewFace{{0, 1, 4}, {}, 0}};
  EXPECT_NE(judge(tilted_replacing_nothing), std::nullopt);
  // The worst of several faces is their largest largest_cosine; one refused face refuses them all.
  const std::array<NewFace, 2> pair{NewFace{{0, 1, 2}, up, 1}, NewFace{{1, 5, 2}, up, 1}};
  EXPECT_EQ(judge(pair), std::optional<double>(std::max(face_cosine(Triangle{0, 1, 2}, position),
                                                        face_cosine(Triangle{1, 5, 2}, position))));
  const std::array<NewFace, 2> one_bad{NewFace{{0, 1, 2}, up, 1}, NewFace{{0, 2, 1}, up, 1}};
  EXPECT_EQ(judge(one_bad), std::nullopt);
}

// ALGORITHM.md 5.5.0 "Roles", written out row by row from the text rather than derived: for a short edge
// (x, y), x < y, the collapses tried in order, each naming the removed vertex ('x' removed into y, 'y'
// removed into x), and whether a long edge (x, y) may be split.
//   neither a feature:                       x into y;                 split
//   exactly one a feature:                   the free one into it;     no split
//   both features, crease edge of the mesh:  x into y if x is a crease vertex, then y into x if y is;
//                                            no split
//   both features, not a crease edge:        no collapse;              split
struct RoleRow {
  LengthRole x;
  LengthRole y;
  bool crease_edge;
  std::string removed;  // the removed vertex of each attempt, in order
  bool split;
};
constexpr LengthRole kFree = LengthRole::kFree, kCrease = LengthRole::kCrease, kFixed = LengthRole::kFixed;
const std::vector<RoleRow> kRoleTable{
    {kFree, kFree, false, "x", true},      {kFree, kFree, true, "x", true},
    {kFree, kCrease, false, "x", false},   {kFree, kCrease, true, "x", false},
    {kFree, kFixed, false, "x", false},    {kFree, kFixed, true, "x", false},
    {kCrease, kFree, false, "y", false},   {kCrease, kFree, true, "y", false},
    {kFixed, kFree, false, "y", false},    {kFixed, kFree, true, "y", false},
    {kCrease, kCrease, false, "", true},   {kCrease, kCrease, true, "xy", false},
    {kCrease, kFixed, false, "", true},    {kCrease, kFixed, true, "x", false},
    {kFixed, kCrease, false, "", true},    {kFixed, kCrease, true, "y", false},
    {kFixed, kFixed, false, "", true},     {kFixed, kFixed, true, "", false},
};

std::string role_name(LengthRole r) { return r == kFree ? "free" : r == kCrease ? "crease" : "fixed"; }

TEST(LengthRules, CollapseAttemptsFollowTheRolesTable) {
  ASSERT_EQ(kRoleTable.size(), 18U);  // every ordered pair of the three roles, on and off a crease edge
  for (const RoleRow& row : kRoleTable) {
    SCOPED_TRACE(role_name(row.x) + ", " + role_name(row.y) + (row.crease_edge ? ", crease edge" : ", flat edge"));
    const CollapseAttempts attempts = collapse_attempts(row.x, row.y, row.crease_edge);
    ASSERT_EQ(attempts.count, row.removed.size());
    for (std::size_t i = 0; i < attempts.count; ++i) EXPECT_EQ(attempts.removes_x[i], row.removed[i] == 'x') << i;
  }
}

TEST(LengthRules, NoCollapseEverRemovesAFixedVertexOrACreaseVertexOffACreaseEdge) {
  // The promises of 5.6 that the table makes, checked over every row without the table: a fixed vertex
  // is never the removed one, a crease vertex only on a crease edge of the mesh and into a feature.
  for (const LengthRole x : {kFree, kCrease, kFixed}) {
    for (const LengthRole y : {kFree, kCrease, kFixed}) {
      for (const bool crease_edge : {false, true}) {
        const CollapseAttempts attempts = collapse_attempts(x, y, crease_edge);
        ASSERT_LE(attempts.count, 2U);
        for (std::size_t i = 0; i < attempts.count; ++i) {
          const LengthRole removed = attempts.removes_x[i] ? x : y;
          const LengthRole survivor = attempts.removes_x[i] ? y : x;
          EXPECT_NE(removed, kFixed);
          if (removed == kCrease) {
            EXPECT_TRUE(crease_edge);
            EXPECT_NE(survivor, kFree);
          }
        }
      }
    }
  }
}

TEST(LengthRules, SplitAllowedFollowsTheRolesTable) {
  for (const RoleRow& row : kRoleTable) {
    SCOPED_TRACE(role_name(row.x) + ", " + role_name(row.y) + (row.crease_edge ? ", crease edge" : ", flat edge"));
    EXPECT_EQ(split_allowed(row.x, row.y, row.crease_edge), row.split);
  }
}

// Two faces on the edge x = (0, 0, 0), y = (1, 0, 0): (x, y, o1) with o1 = (0, 1, 0) faces +z; the other,
// (y, x, o2), faces +y for o2 = (0, 0, 1) (a right angle), +z for o2 = (0, -1, 0) (flat) and -z for
// o2 = (0.5, 1, 0) (folded back onto the first). Every normal is an axis vector, so the dot products 0, 1
// and -1 are exact.
//
//   right angle (seen along -x)       flat (from +z)         folded back (from +z)
//      o2                                o1                     o1  o2
//      |                                 |                      |  /
//      x---- o1                          x----y                 x----y
//                                        |
//                                        o2
TEST(LengthRules, CreaseEdgeOfTheMeshComparesTheTwoFaceNormalsWithTheRigidity) {
  std::vector<Vec3> p{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}, {0.0, -1.0, 0.0},
                      {0.5, 1.0, 0.0}};
  const auto at = [&](VertexIndex v) { return p[v]; };
  const VertexIndex x = 0, y = 1, o1 = 2, right = 3, flat = 4, folded = 5;
  ASSERT_EQ(face_normal(Triangle{x, y, o1}, at), (Vec3{0.0, 0.0, 1.0}));
  ASSERT_EQ(face_normal(Triangle{y, x, right}, at), (Vec3{0.0, 1.0, 0.0}));
  ASSERT_EQ(face_normal(Triangle{y, x, flat}, at), (Vec3{0.0, 0.0, 1.0}));
  ASSERT_EQ(face_normal(Triangle{y, x, folded}, at), (Vec3{0.0, 0.0, -1.0}));
  // The default rigidity 0.15: a right angle is a crease edge, a flat pair is not.
  EXPECT_TRUE(is_crease_edge(x, y, o1, right, at, 0.15));
  EXPECT_FALSE(is_crease_edge(x, y, o1, flat, at, 0.15));
  EXPECT_TRUE(is_crease_edge(x, y, o1, folded, at, 0.15));
  // The threshold is strict (dot < r): at r equal to the dot product, not a crease edge; just above, one.
  EXPECT_FALSE(is_crease_edge(x, y, o1, right, at, 0.0));
  EXPECT_TRUE(is_crease_edge(x, y, o1, right, at, std::numeric_limits<double>::denorm_min()));
  EXPECT_FALSE(is_crease_edge(x, y, o1, flat, at, 1.0));
  EXPECT_TRUE(is_crease_edge(x, y, o1, flat, at, std::nextafter(1.0, 2.0)));
  EXPECT_FALSE(is_crease_edge(x, y, o1, folded, at, -1.0));
  EXPECT_TRUE(is_crease_edge(x, y, o1, folded, at, std::nextafter(-1.0, 0.0)));
  // The same edge seen from its other end (y, x, with the faces swapped) gives the same answer: the
  // faces' normals come from their canonical corners, whichever way the edge is named.
  for (const double r : {0.0, 0.15, 1.0}) {
    for (const VertexIndex o2 : {right, flat, folded}) {
      EXPECT_EQ(is_crease_edge(y, x, o2, o1, at, r), is_crease_edge(x, y, o1, o2, at, r)) << r << " " << o2;
    }
  }
  // A degenerate face (o2 on the line through x and y) has the zero normal, so its edges are crease edges
  // of the mesh exactly when r > 0 (ALGORITHM.md 5.5.0).
  p.push_back({2.0, 0.0, 0.0});
  const VertexIndex on_the_line = 6;
  ASSERT_EQ(face_normal(Triangle{y, x, on_the_line}, at), (Vec3{}));
  EXPECT_TRUE(is_crease_edge(x, y, o1, on_the_line, at, 0.15));
  EXPECT_TRUE(is_crease_edge(x, y, o1, on_the_line, at, std::numeric_limits<double>::denorm_min()));
  EXPECT_FALSE(is_crease_edge(x, y, o1, on_the_line, at, 0.0));
  EXPECT_FALSE(is_crease_edge(x, y, o1, on_the_line, at, -0.5));
  // Current positions, not the ones the faces had before: lifting o2 out of the plane makes the flat pair
  // a right angle.
  p[flat] = {0.0, 0.0, 1.0};
  EXPECT_TRUE(is_crease_edge(x, y, o1, flat, at, 0.15));
}

}  // namespace
}  // namespace mesh567
