// Known answers for low-valence removal's placement rules (ALGORITHM.md §1.4, §1.5), which both
// implementations call: a rule shared by both is invisible to the differential tests, so it is pinned
// down here by hand-computed exact values.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "core/phases/provenance.hpp"

namespace mesh567 {
namespace {

Rational r(std::int64_t p, std::int64_t q) { return Rational(p, q); }

TEST(Provenance, InputCornersPutTheirCoordinatesInTheirHostSlots) {
  // Host (2, 5, 7); the sector's corners listed as (7, 2, 5).
  const Provenance p = compose_provenance({2, 5, 7}, {r(1, 3), r(1, 6), r(1, 2)}, {7, 2, 5}, 8, {});
  EXPECT_EQ(p.host, (std::array<VertexIndex, 3>{2, 5, 7}));
  EXPECT_EQ(p.bary, (std::array<Rational, 3>{r(1, 6), r(1, 2), r(1, 3)}));
}

TEST(Provenance, NewCornersComposeTheirOwnProvenance) {
  //   2
  //   |  \        vertex 3 is the midpoint of 0-1 (an earlier pattern's spoke point);
  //   |    \      the new point is the midpoint of 3-2, so a quarter, a quarter and a half.
  //   0--3--1
  const std::vector<Provenance> earlier{{{0, 1, 2}, {r(1, 2), r(1, 2), r(0, 1)}}};
  const Provenance p = compose_provenance({0, 1, 2}, {r(1, 2), r(0, 1), r(1, 2)}, {3, 1, 2}, 3, earlier);
  EXPECT_EQ(p.bary, (std::array<Rational, 3>{r(1, 4), r(1, 4), r(1, 2)}));
  // A corner that is both new and weighted on every host vertex.
  const std::vector<Provenance> centre{{{0, 1, 2}, {r(1, 3), r(1, 3), r(1, 3)}}};
  const Provenance q = compose_provenance({0, 1, 2}, {r(1, 2), r(1, 2), r(0, 1)}, {3, 0, 1}, 3, centre);
  EXPECT_EQ(q.bary, (std::array<Rational, 3>{r(2, 3), r(1, 6), r(1, 6)}));
}

TEST(Provenance, AWeightOutsideTheHostIsALogicError) {
  EXPECT_THROW(compose_provenance({0, 1, 2}, {r(1, 2), r(1, 2), r(0, 1)}, {0, 4, 2}, 5, {}), std::logic_error);
  // A zero coordinate on a foreign corner adds nothing and is allowed (spoke points have one).
  EXPECT_NO_THROW(compose_provenance({0, 1, 2}, {r(1, 2), r(1, 2), r(0, 1)}, {0, 1, 4}, 5, {}));
}

TEST(Provenance, PositionIsTheWeightedSumInHostOrder) {
  const Provenance p{{0, 1, 2}, {r(1, 4), r(1, 4), r(1, 2)}};
  EXPECT_EQ(provenance_position(p, {0, 0, 0}, {4, 0, 0}, {0, 8, 0}), (Vec3{1, 4, 0}));
  // Left to right in rounded doubles: (w0 * a + w1 * b) + w2 * c.
  const Provenance third{{0, 1, 2}, {r(1, 3), r(1, 3), r(1, 3)}};
  const Vec3 a{0.1, 1e16, -3}, b{0.2, 1, 7}, c{0.3, -1e16, 11};
  const double w = 1.0 / 3.0;
  const Vec3 expected{(w * a.x + w * b.x) + w * c.x, (w * a.y + w * b.y) + w * c.y, (w * a.z + w * b.z) + w * c.z};
  EXPECT_EQ(provenance_position(third, a, b, c), expected);
}

}  // namespace
}  // namespace mesh567
