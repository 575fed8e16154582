// The floor under a computed quadric error (core/numeric/quadric_floor.hpp): its formulas, and that the
// error of a sum of face quadrics, merged as decimation merges them and evaluated anywhere in the box,
// never rounds below minus the floor — on nearly flat patches, where it does round below zero.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/numeric/face_geometry.hpp"
#include "core/numeric/quadric.hpp"
#include "core/numeric/quadric_floor.hpp"

namespace mesh567::numeric {
namespace {

constexpr double kU = 0x1p-53;

TEST(QuadricFloor, MaxAbsEntryIsTheLargestMagnitude) {
  Quadric q;
  q.xx = 0.5;
  q.yw = -3.0;
  q.ww = 2.0;
  EXPECT_EQ(max_abs_entry(q), 3.0);
  EXPECT_EQ(max_abs_entry(Quadric{}), 0.0);
}

TEST(QuadricFloor, KnownAnswers) {
  EXPECT_EQ(summed_slack(1.0), 64.0 * kU);
  EXPECT_EQ(summed_slack(0.0), 0.0);
  Quadric merged;
  merged.zz = -4.0;
  EXPECT_EQ(merged_slack(0.0, 0.0, merged), 144.0 * kU);
  EXPECT_EQ(merged_slack(1.0, 2.0, Quadric{}), 3.0 * (1.0 + 4.0 * kU));
  EXPECT_EQ(floor_of_sum(1.0, 2.0, 1.0), 64.0 * 4.0 * 3.0);
  EXPECT_EQ(floor_of_sum(0.0, 0.0, 1e6), 0.0);
}

// A vertex quadric as decimation builds it: the face quadrics of a few triangles summed from zero, with
// their slack.
struct Summed {
  Quadric q;
  double slack = 0.0;
};

Summed sum_of_faces(const std::vector<std::array<Vec3, 3>>& faces) {
  Summed s;
  double entries = 0.0;
  for (const auto& f : faces) {
    const Quadric face = face_quadric(f[0], f[1], f[2]);
    s.q = s.q + face;
    entries += max_abs_entry(face);
  }
  s.slack = summed_slack(entries);
  return s;
}

// Triangles near the plane z = height (every corner off it by at most `bump`), corners in [-reach, reach]
// in x and y: the patches where the computed error of an on-plane point rounds to either side of zero.
rc::Gen<std::array<Vec3, 3>> flat_face(double reach, double height, double bump) {
  const auto coordinate = rc::gen::map(rc::gen::inRange(-1000000, 1000001),
                                       [reach](int i) { return reach * static_cast<double>(i) / 1e6; });
  const auto offset = rc::gen::map(rc::gen::inRange(-1000, 1001),
                                   [height, bump](int i) { return height + bump * static_cast<double>(i) / 1e3; });
  const auto corner = rc::gen::construct<Vec3>(coordinate, coordinate, offset);
  return rc::gen::construct<std::array<Vec3, 3>>(corner, corner, corner);
}

RC_GTEST_PROP(QuadricFloor, ComputedErrorNeverBelowMinusTheFloor, ()) {
  const double reach = std::ldexp(1.0, *rc::gen::inRange(-6, 7));
  const double height = reach * static_cast<double>(*rc::gen::inRange(-100, 101)) / 100.0;
  const double bump = reach * std::ldexp(1.0, *rc::gen::inRange(-60, -10));
  // Up to 8 vertex quadrics of up to 7 faces each, merged pairwise in a random order like collapses.
  std::vector<Summed> vertices;
  const int count = *rc::gen::inRange(2, 9);
  for (int v = 0; v < count; ++v) {
    vertices.push_back(sum_of_faces(*rc::gen::container<std::vector<std::array<Vec3, 3>>>(
        static_cast<std::size_t>(*rc::gen::inRange(1, 8)), flat_face(reach, height, bump))));
  }
  while (vertices.size() > 2) {
    const auto i = static_cast<std::size_t>(*rc::gen::inRange<std::size_t>(0, vertices.size() - 1));
    Summed merged;
    merged.q = vertices[i].q + vertices[i + 1].q;
    merged.slack = merged_slack(vertices[i].slack, vertices[i + 1].slack, merged.q);
    vertices[i] = merged;
    vertices.erase(vertices.begin() + static_cast<std::ptrdiff_t>(i) + 1);
  }
  const Quadric q = vertices[0].q + vertices[1].q;
  const double floor = floor_of_sum(vertices[0].slack, vertices[1].slack, reach + std::fabs(height) + bump);
  const auto coordinate = rc::gen::map(rc::gen::inRange(-1000000, 1000001),
                                       [reach](int i) { return reach * static_cast<double>(i) / 1e6; });
  bool negative = false;
  for (int k = 0; k < 16; ++k) {
    const Vec3 p{*coordinate, *coordinate, height};
    const double error = evaluate(q, p);
    negative = negative || error < 0.0;
    RC_ASSERT(error >= -floor);
  }
  RC_CLASSIFY(negative, "some computed error below zero");
}

}  // namespace
}  // namespace mesh567::numeric
