// The shared numeric kernel: plane quadrics measure squared distance, their optimum is the planes'
// intersection, and the closest point on a triangle agrees with an independent brute force in every
// Voronoi region; a cap is a face with an angle above about 140 degrees at the corner asked about.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/numeric/closest_point.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/nearest_vertex.hpp"
#include "core/numeric/quadric.hpp"

namespace mesh567::numeric {
namespace {

rc::Gen<double> coordinate() {
  return rc::gen::map(rc::gen::inRange(-1000, 1001), [](int i) { return static_cast<double>(i) / 100.0; });
}

rc::Gen<Vec3> point() {
  return rc::gen::construct<Vec3>(coordinate(), coordinate(), coordinate());
}

double plane_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = unit_normal(a, b, c);
  return dot(n, p - a);
}

RC_GTEST_PROP(Quadric, PlaneQuadricIsSquaredDistance, ()) {
  const Vec3 a = *point();
  const Vec3 b = *point();
  const Vec3 c = *point();
  RC_PRE(!is_degenerate(a, b, c));
  const Vec3 p = *point();
  const double distance = plane_distance(p, a, b, c);
  const double scale = 1.0 + squared_norm(p) + squared_norm(a);
  RC_ASSERT(std::abs(evaluate(face_quadric(a, b, c), p) - distance * distance) <= 1e-9 * scale);
}

RC_GTEST_PROP(Quadric, SumEvaluatesToSumOfSquaredDistances, ()) {
  const std::array<Vec3, 6> corners{*point(), *point(), *point(), *point(), *point(), *point()};
  RC_PRE(!is_degenerate(corners[0], corners[1], corners[2]) && !is_degenerate(corners[3], corners[4], corners[5]));
  const Vec3 p = *point();
  const double d1 = plane_distance(p, corners[0], corners[1], corners[2]);
  const double d2 = plane_distance(p, corners[3], corners[4], corners[5]);
  const Quadric q = face_quadric(corners[0], corners[1], corners[2]) + face_quadric(corners[3], corners[4], corners[5]);
  const double scale = 1.0 + squared_norm(p) + squared_norm(corners[0]) + squared_norm(corners[3]);
  RC_ASSERT(std::abs(evaluate(q, p) - (d1 * d1 + d2 * d2)) <= 1e-9 * scale);
}

TEST(Quadric, DegenerateFaceGivesZeroQuadric) {
  EXPECT_EQ(face_quadric({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), Quadric{});
}

TEST(Quadric, OptimumOfThreeCoordinatePlanesIsTheirCorner) {
  // The planes x = 1, y = -2, z = 3 meet in one point.
  const Quadric q = face_quadric({1, 0, 0}, {1, 1, 0}, {1, 0, 1}) + face_quadric({0, -2, 0}, {0, -2, 1}, {1, -2, 0}) +
                    face_quadric({0, 0, 3}, {1, 0, 3}, {0, 1, 3});
  const auto p = optimum(q);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x, 1.0, 1e-12);
  EXPECT_NEAR(p->y, -2.0, 1e-12);
  EXPECT_NEAR(p->z, 3.0, 1e-12);
  EXPECT_NEAR(evaluate(q, *p), 0.0, 1e-12);
}

RC_GTEST_PROP(Quadric, OptimumOfThreeGeneralPlanesIsTheirIntersection, ()) {
  const Vec3 target = *point();
  // Tilted coordinate planes through `target`: their normals stay far from coplanar.
  const auto tilt = [] { return *rc::gen::inRange(-300, 301) / 1000.0; };
  std::array<Vec3, 3> normals{Vec3{1, tilt(), tilt()}, Vec3{tilt(), 1, tilt()}, Vec3{tilt(), tilt(), 1}};
  Quadric q;
  for (const Vec3& n : normals) {
    const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 u = cross(n, helper);
    const Vec3 v = cross(n, u);
    q = q + face_quadric(target, target + u, target + v);
  }
  const auto p = optimum(q);
  RC_ASSERT(p.has_value());
  RC_ASSERT(norm(*p - target) <= 1e-8 * (1.0 + norm(target)));
}

TEST(Quadric, ParallelPlanesAreIllConditioned) {
  // Two parallel planes and a third almost parallel one: the minimiser is a line, not a point.
  const Quadric q = face_quadric({0, 0, 0}, {1, 0, 0}, {0, 1, 0}) + face_quadric({0, 0, 1}, {1, 0, 1}, {0, 1, 1}) +
                    face_quadric({0, 0, 2}, {1, 0, 2.001}, {0, 1, 2});
  EXPECT_FALSE(optimum(q).has_value());
  EXPECT_FALSE(optimum(Quadric{}).has_value());
}

// Independent of the region logic: the interior projection when it lies inside, else the best of the
// three clamped edge projections.
Vec3 brute_force_closest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const Vec3 q = p - (dot(p - a, n) / squared_norm(n)) * n;
  const bool inside = dot(cross(b - a, q - a), n) >= 0 && dot(cross(c - b, q - b), n) >= 0 &&
                      dot(cross(a - c, q - c), n) >= 0;
  if (inside) return q;
  const std::array<Vec3, 3> edges{segment_closest_point(p, a, b), segment_closest_point(p, b, c),
                                  segment_closest_point(p, c, a)};
  return *std::min_element(edges.begin(), edges.end(), [&](const Vec3& l, const Vec3& r) {
    return squared_norm(p - l) < squared_norm(p - r);
  });
}

enum class Region { a, b, c, ab, bc, ca, face };

// A point whose closest point on the fixed triangle lies in the requested region, pushed off the plane.
Vec3 point_in_region(Region region, double s, double t, double height) {
  const Vec3 a{0, 0, 0};
  const Vec3 b{4, 0, 0};
  const Vec3 c{1, 3, 0};
  const Vec3 up{0, 0, height};
  switch (region) {
    case Region::a: return a + Vec3{-s - 0.1, -t - 0.1, 0} + up;
    case Region::b: return b + Vec3{s + 0.1, -t * 0.5 - 0.1, 0} + up;
    case Region::c: return c + Vec3{0, s + 0.1, 0} + up;
    case Region::ab: return Vec3{0.2 + 3.6 * t, -s - 0.1, 0} + up;
    case Region::bc: return b + t * (c - b) + (s + 0.1) * Vec3{3, 3, 0} / norm(Vec3{3, 3, 0}) + up;
    case Region::ca: return c + t * (a - c) + (s + 0.1) * Vec3{-3, 1, 0} / norm(Vec3{-3, 1, 0}) + up;
    case Region::face: return a + (0.1 + 0.4 * t) * (b - a) + (0.1 + 0.4 * s) * (c - a) + up;
  }
  return up;
}

RC_GTEST_PROP(ClosestPoint, AgreesWithBruteForceInEveryRegion, ()) {
  const Region region = *rc::gen::element(Region::a, Region::b, Region::c, Region::ab, Region::bc, Region::ca,
                                          Region::face);
  const double s = *rc::gen::inRange(0, 1000) / 1000.0;
  const double t = *rc::gen::inRange(1, 1000) / 1000.0;
  const double height = *rc::gen::inRange(-2000, 2001) / 1000.0;
  const Vec3 a{0, 0, 0};
  const Vec3 b{4, 0, 0};
  const Vec3 c{1, 3, 0};
  const Vec3 p = point_in_region(region, s, t, height);
  const Vec3 got = closest_point_on_triangle(p, a, b, c);
  RC_ASSERT(norm(got - brute_force_closest(p, a, b, c)) <= 1e-12);
  switch (region) {
    case Region::a: RC_ASSERT(got == a); break;
    case Region::b: RC_ASSERT(got == b); break;
    case Region::c: RC_ASSERT(got == c); break;
    case Region::face: RC_ASSERT(std::abs(got.x - p.x) + std::abs(got.y - p.y) <= 1e-12); break;
    default: RC_ASSERT(std::abs(got.z) <= 1e-12); break;
  }
}

RC_GTEST_PROP(ClosestPoint, AgreesWithBruteForceOnRandomTriangles, ()) {
  const Vec3 a = *point();
  const Vec3 b = *point();
  const Vec3 c = *point();
  RC_PRE(!is_degenerate(a, b, c));
  const Vec3 p = *point();
  const Vec3 got = closest_point_on_triangle(p, a, b, c);
  const Vec3 expected = brute_force_closest(p, a, b, c);
  const double scale = 1.0 + norm(p) + norm(a) + norm(b) + norm(c);
  RC_ASSERT(std::abs(norm(p - got) - norm(p - expected)) <= 1e-9 * scale);
}

TEST(ClosestPoint, DegenerateTriangleFallsBackToItsEdges) {
  // a, b and c on one line: the answer is the nearest point of the segment from a to c.
  const Vec3 got = closest_point_on_triangle({1, 1, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0});
  EXPECT_NEAR(norm(got - Vec3{1, 0, 0}), 0.0, 1e-15);
}

TEST(FaceGeometry, DegeneracyIsScaleInvariant) {
  for (const double scale : {1e-6, 1.0, 1e6}) {
    EXPECT_FALSE(is_degenerate(Vec3{0, 0, 0} * scale, Vec3{1, 0, 0} * scale, Vec3{0, 1, 0} * scale));
    EXPECT_TRUE(is_degenerate(Vec3{0, 0, 0} * scale, Vec3{1, 0, 0} * scale, Vec3{0.5, 1e-8, 0} * scale));
  }
}

// ALGORITHM.md 0.3: a cap is a face whose angle at the given corner is above about 140 degrees
// (cos 140 = -0.766); the corners here are at several scales and off the coordinate planes.
TEST(FaceGeometry, CapIsAnAngleAboveAbout140Degrees) {
  const double pi = std::acos(-1.0);
  const Vec3 apex{0.3, -0.2, 0.7};
  for (const double scale : {1e-3, 1.0, 1e3}) {
    const auto side = [&](double degrees) {
      const double t = degrees * pi / 180.0;
      return apex + scale * Vec3{std::cos(t), std::sin(t) * 0.6, std::sin(t) * 0.8};
    };
    const Vec3 a = apex + scale * Vec3{1.0, 0.0, 0.0};
    EXPECT_TRUE(is_cap(apex, a, side(150.0))) << scale;
    EXPECT_TRUE(is_cap(apex, side(150.0), a)) << scale;
    EXPECT_TRUE(is_cap(apex, a, 3.0 * side(179.0) - 2.0 * apex)) << scale;  // a longer side changes nothing
    EXPECT_FALSE(is_cap(apex, a, side(130.0))) << scale;
    EXPECT_FALSE(is_cap(apex, side(130.0), a)) << scale;
    EXPECT_FALSE(is_cap(apex, a, side(90.0))) << scale;
    // A zero side has no angle: dot(u, v) = 0 is not below 0.
    EXPECT_FALSE(is_cap(apex, apex, side(150.0))) << scale;
    EXPECT_FALSE(is_cap(apex, side(150.0), apex)) << scale;
    EXPECT_FALSE(is_cap(apex, apex, apex)) << scale;
  }
}

// Faces built with a given angle at o (10 to 180 degrees, any lengths, any plane): a cap exactly when
// the angle is above acos(-0.766), away from that boundary; and the same whichever of a and b comes first,
// bit for bit (the products and sums are the same ones).
RC_GTEST_PROP(FaceGeometry, CapIsSymmetricAndMatchesTheAngle, ()) {
  const Vec3 o = *point(), a = *point(), other = *point();
  const Vec3 u = a - o;
  const Vec3 w = cross(u, other - o);
  RC_PRE(norm(u) > 0.1 && norm(w) > 0.1 * norm(u));
  // (At full size: inRange draws near its lower end at the small sizes rapidcheck starts with.)
  const double degrees = *rc::gen::resize(100, rc::gen::inRange(1000, 18001)) / 100.0;
  const double t = degrees * std::acos(-1.0) / 180.0;
  const double length = *rc::gen::inRange(1, 1000) / 100.0;
  const Vec3 across = cross(w, u) / norm(cross(w, u));  // in the plane of u and other, at right angles to u
  const Vec3 b = o + length * (std::cos(t) * (u / norm(u)) + std::sin(t) * across);
  RC_ASSERT(is_cap(o, a, b) == is_cap(o, b, a));
  const double bound = std::acos(-0.766) * 180.0 / std::acos(-1.0);
  if (degrees > bound + 1e-6) RC_ASSERT(is_cap(o, a, b));
  if (degrees < bound - 1e-6) RC_ASSERT(!is_cap(o, a, b));
  RC_CLASSIFY(is_cap(o, a, b), "cap");
}

// The header comments are the specification a second implementation follows; these restate them
// literally and demand the same bits.
RC_GTEST_PROP(Quadric, EvaluationFollowsTheDocumentedOrder, ()) {
  const Quadric q = face_quadric(*point(), *point(), *point()) + face_quadric(*point(), *point(), *point());
  const Vec3 p = *point();
  const double x = p.x, y = p.y, z = p.z;
  const double documented = ((((((((q.xx * x * x + 2 * q.xy * x * y) + 2 * q.xz * x * z) + 2 * q.xw * x) +
                                  q.yy * y * y) + 2 * q.yz * y * z) + 2 * q.yw * y) + q.zz * z * z) +
                              2 * q.zw * z) + q.ww;
  RC_ASSERT(evaluate(q, p) == documented);
}

RC_GTEST_PROP(Quadric, FaceQuadricFollowsTheDocumentedFormula, ()) {
  const Vec3 a = *point(), b = *point(), c = *point();
  const Vec3 area = cross(b - a, c - a);
  const double length = std::sqrt((area.x * area.x + area.y * area.y) + area.z * area.z);
  RC_PRE(length > 0.0);
  const Vec3 n{area.x / length, area.y / length, area.z / length};
  const double d = -((n.x * a.x + n.y * a.y) + n.z * a.z);
  const Quadric expected{n.x * n.x, n.x * n.y, n.x * n.z, n.x * d, n.y * n.y,
                         n.y * n.z, n.y * d,   n.z * n.z, n.z * d, d * d};
  RC_ASSERT(face_quadric(a, b, c) == expected);
}

std::vector<Vec3> point_cloud(int count, int grid) {
  // Coordinates on a coarse lattice, so exact ties and duplicate points are common.
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i) {
    points.push_back({static_cast<double>(*rc::gen::inRange(0, grid)), static_cast<double>(*rc::gen::inRange(0, grid)),
                      static_cast<double>(*rc::gen::inRange(0, grid)) * 0.5});
  }
  return points;
}

RC_GTEST_PROP(NearestVertex, GridAgreesWithBruteForceIncludingTies, ()) {
  const int grid = *rc::gen::inRange(1, 12);
  const std::vector<Vec3> points = point_cloud(*rc::gen::inRange(1, 300), grid);
  const NearestVertexGrid search(points);
  for (int k = 0; k < 50; ++k) {
    // Queries inside, on and well outside the points' bounding box.
    const Vec3 q{*rc::gen::inRange(-3 * grid, 4 * grid) * 0.5, *rc::gen::inRange(-3 * grid, 4 * grid) * 0.5,
                 *rc::gen::inRange(-3 * grid, 4 * grid) * 0.25};
    VertexIndex expected = 0;
    for (VertexIndex i = 1; i < points.size(); ++i) {
      if (squared_norm(points[i] - q) < squared_norm(points[expected] - q)) expected = i;
    }
    RC_ASSERT(search.nearest(q) == expected);
  }
}

TEST(NearestVertex, SinglePointAndCoincidentPoints) {
  EXPECT_EQ(NearestVertexGrid({{1, 2, 3}}).nearest({100, -5, 0}), 0U);
  EXPECT_EQ(NearestVertexGrid({{1, 1, 1}, {0, 0, 0}, {0, 0, 0}}).nearest({0.1, 0, 0}), 1U);
}

}  // namespace
}  // namespace mesh567::numeric
