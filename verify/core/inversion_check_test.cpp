// Enhancement's inverted-face test (ALGORITHM.md 5.4, core/phases/inversion_check.hpp) gives exactly the
// quality metric's answer, which a brute-force scan over every input triangle gives too: known answers
// inside a thin slab, where the nearest input face of a face lying just above the bottom is the bottom,
// and a property over faces scattered near generated meshes and thin boxes, with hints near and far, with
// neighbourhoods built on first use and ahead (prepare).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/metrics/inverted_face.hpp"
#include "core/phases/input_surface.hpp"
#include "core/phases/inversion_check.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/inverted_faces.hpp"
#include "verify/support/sharp_box.hpp"

namespace mesh567 {
namespace {

//! The brute-force answer for one face with canonical corners p0, p1, p2.
bool inverted_by_brute_force(const Vec3& p0, const Vec3& p1, const Vec3& p2, const TriangleSoup& input) {
  TriangleSoup face;
  face.positions = {p0, p1, p2};
  face.triangles = {{0, 1, 2}};
  return verify::inverted_faces_by_brute_force(face, input) == 1;
}

// The slab [0, 2] x [0, 2] x [0, 0.02], seen from the side, and a small face parallel to it at height z:
//
//   z = 0.02  +-------------------------+   top, facing up
//   z = 0.015       ===== (nearer the top)
//   z = 0.005       ===== (nearer the bottom)
//   z = 0     +-------------------------+   bottom, facing down
//
// Facing up, the face is inverted near the bottom and not near the top; facing down, the other way round.
// Every hint certifies the upper cases from its neighbourhood or falls back to the whole input alike.
TEST(InversionCheck, FacesInsideAThinSlabAreJudgedByTheNearerSide) {
  const TriangleSoup slab = verify::sharp_box({0.0, 1.0, 2.0}, {0.0, 1.0, 2.0}, {0.0, 0.02});
  const InputSurface surface(slab, 0.15);
  InversionCheck check(surface);
  for (const double z : {0.015, 0.005}) {
    const Vec3 a{0.9, 0.9, z}, b{1.1, 0.9, z}, c{1.0, 1.1, z};
    const bool near_top = z > 0.01;
    for (VertexIndex hint = 0; hint < slab.positions.size(); ++hint) {
      EXPECT_EQ(check.inverted(a, b, c, {hint, hint, hint}), !near_top) << "z " << z << " hint " << hint;
      EXPECT_EQ(check.inverted(a, c, b, {hint, hint, hint}), near_top) << "z " << z << " hint " << hint;
    }
    EXPECT_EQ(inverted_by_brute_force(a, b, c, slab), !near_top);
    EXPECT_EQ(metrics::is_inverted(surface.triangles(), a, b, c), !near_top);
  }
}

TEST(InversionCheck, ZeroAreaFaceIsNeverInverted) {
  const TriangleSoup slab = verify::sharp_box({0.0, 1.0}, {0.0, 1.0}, {0.0, 0.02});
  const InputSurface surface(slab, 0.15);
  InversionCheck check(surface);
  const Vec3 a{0.2, 0.2, 0.005};
  EXPECT_FALSE(check.inverted(a, a, {0.4, 0.2, 0.005}, {0, 1, 2}));
}

//! Faces made from an input triangle's corners, each moved by up to `spread` of the mesh's size, half of
//! them turned over, checked with hints drawn from the triangle's corners and from anywhere.
void check_scattered_faces(const TriangleSoup& input, double spread) {
  const InputSurface surface(input, 0.15);
  InversionCheck check(surface);
  // Built ahead for every input vertex, in two ranges: the neighbourhoods are those built on first use.
  InversionCheck prepared(surface);
  std::vector<VertexIndex> every_vertex(input.positions.size());
  for (VertexIndex j = 0; j < every_vertex.size(); ++j) every_vertex[j] = j;
  prepared.prepare(every_vertex, [](std::size_t n, const auto& body) {
    body(0, n / 2);
    body(n / 2, n);
  });
  Vec3 lo = input.positions.front(), hi = lo;
  for (const Vec3& p : input.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double size = norm(hi - lo) * spread;
  const auto offset = [&] {
    const auto unit = [] { return static_cast<double>(*rc::gen::inRange(-1024, 1025)) / 1024.0; };
    return Vec3{unit() * size, unit() * size, unit() * size};
  };
  std::size_t inverted = 0;
  for (int i = 0; i < 60; ++i) {
    const Triangle& t = input.triangles[*rc::gen::inRange<std::size_t>(0, input.triangles.size())];
    std::array<Vec3, 3> p{input.positions[t[0]] + offset(), input.positions[t[1]] + offset(),
                          input.positions[t[2]] + offset()};
    if (*rc::gen::arbitrary<bool>()) std::swap(p[1], p[2]);
    const auto any_vertex = [&] {
      return static_cast<VertexIndex>(*rc::gen::inRange<std::size_t>(0, input.positions.size()));
    };
    const std::array<VertexIndex, 3> hints = *rc::gen::arbitrary<bool>()
                                                 ? std::array<VertexIndex, 3>{t[0], t[1], t[2]}
                                                 : std::array<VertexIndex, 3>{any_vertex(), any_vertex(), any_vertex()};
    const bool want = inverted_by_brute_force(p[0], p[1], p[2], input);
    RC_ASSERT(metrics::is_inverted(surface.triangles(), p[0], p[1], p[2]) == want);
    RC_ASSERT(check.inverted(p[0], p[1], p[2], hints) == want);
    RC_ASSERT(prepared.inverted(p[0], p[1], p[2], hints) == want);
    inverted += want ? 1 : 0;
  }
  RC_CLASSIFY(inverted > 0, "some inverted");
}

RC_GTEST_PROP(InversionCheck, AgreesWithBruteForceNearClosedMeshes, ()) {
  check_scattered_faces(*rc::gen::resize(25, verify::closed_mesh()), *rc::gen::element(0.0, 0.01, 0.05));
}

RC_GTEST_PROP(InversionCheck, AgreesWithBruteForceNearSharpBoxes, ()) {
  check_scattered_faces(*verify::sharp_box(), *rc::gen::element(0.0, 0.01, 0.05));
}

}  // namespace
}  // namespace mesh567
