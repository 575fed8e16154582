// Decimation's mesh-free rules (core/decimation_rules.hpp), each by known answers: the option checks,
// the valence rules of collapses and flips, the crease slide, the target of the quadric and its
// fallbacks, the cost and its regularity factor, rule 5's fallback order, the flatness test, the canonical rotation, and the
// collapse loop's stop reasons and counts.
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/canonical_triangle.hpp"
#include "core/decimation_rules.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/quadric.hpp"

namespace mesh567 {
namespace {

using numeric::Quadric;

// The plane z = 0: Q(p) = z².
Quadric floor_plane() { return numeric::face_quadric({0, 0, 0}, {1, 0, 0}, {0, 1, 0}); }

TEST(DecimationRules, OptionsAreChecked) {
  EXPECT_NO_THROW(check_decimate_options(DecimateOptions{}));
  for (const auto& bad : std::vector<void (*)(DecimateOptions&)>{
           [](DecimateOptions& o) { o.flip_flatness = std::numeric_limits<double>::quiet_NaN(); },
           [](DecimateOptions& o) { o.length_weight = -0.1; },
           [](DecimateOptions& o) { o.length_weight = std::numeric_limits<double>::infinity(); },
           [](DecimateOptions& o) { o.slide_tolerance = -1.0; },
           [](DecimateOptions& o) { o.slide_tolerance = std::numeric_limits<double>::infinity(); },
           [](DecimateOptions& o) { o.regularity_weight = kMaxRegularityWeight + 1; }}) {
    DecimateOptions options;
    bad(options);
    EXPECT_THROW(check_decimate_options(options), std::invalid_argument);
  }
  DecimateOptions zero;
  zero.length_weight = 0.0;
  zero.flip_flatness = -1.0;
  zero.regularity_weight = 0;
  EXPECT_NO_THROW(check_decimate_options(zero));
  DecimateOptions strongest;
  strongest.regularity_weight = kMaxRegularityWeight;
  EXPECT_NO_THROW(check_decimate_options(strongest));
}

TEST(DecimationRules, CollapseValences) {
  EXPECT_TRUE(collapse_valences_allowed(5, 5, 6, 6));   // merged 6
  EXPECT_TRUE(collapse_valences_allowed(5, 6, 7, 6));   // merged 7
  EXPECT_TRUE(collapse_valences_allowed(6, 5, 6, 7));
  EXPECT_FALSE(collapse_valences_allowed(6, 6, 6, 6));  // merged 8
  EXPECT_FALSE(collapse_valences_allowed(5, 7, 6, 6));
  EXPECT_FALSE(collapse_valences_allowed(5, 5, 5, 6));  // u1 would fall to 4
  EXPECT_FALSE(collapse_valences_allowed(5, 5, 6, 5));
  EXPECT_TRUE(collapse_valences_allowed(4, 5, 6, 6));   // merged 5 (not met in a 5-6-7 mesh, but the rule)
  EXPECT_FALSE(collapse_valences_allowed(4, 4, 6, 6));  // merged 4
}

TEST(DecimationRules, FlipValences) {
  EXPECT_TRUE(flip_valences_allowed(6, 6, 6, 6));
  EXPECT_TRUE(flip_valences_allowed(7, 6, 5, 5));
  EXPECT_FALSE(flip_valences_allowed(5, 6, 6, 6));
  EXPECT_FALSE(flip_valences_allowed(6, 5, 6, 6));
  EXPECT_FALSE(flip_valences_allowed(6, 6, 7, 6));
  EXPECT_FALSE(flip_valences_allowed(6, 6, 6, 7));
}

TEST(DecimationRules, CreaseSlide) {
  const Quadric q = floor_plane();
  // Both endpoints on the plane: error 0 <= tau * 1.
  EXPECT_TRUE(crease_slides(q, {0, 0, 0}, {1, 0, 0}, 0.3));
  EXPECT_FALSE(crease_slides(q, {0, 0, 0}, {1, 0, 0}, 0.0));  // tau 0: never
  // One endpoint 0.5 above, the other 0.6: min error 0.25 against 0.3 * |pb - pa|² = 0.3 * 1.01.
  EXPECT_TRUE(crease_slides(q, {0, 0, 0.5}, {1, 0, 0.6}, 0.3));
  EXPECT_FALSE(crease_slides(q, {0, 0, 0.5}, {1, 0, 0.6}, 0.2));
}

TEST(DecimationRules, SlideLandsOnTheLowerError) {
  const Quadric q = floor_plane();
  EXPECT_TRUE(slide_lands_on_b(q, {0, 0, 1}, {0, 0, 0.5}));
  EXPECT_FALSE(slide_lands_on_b(q, {0, 0, 0.5}, {0, 0, 1}));
  EXPECT_FALSE(slide_lands_on_b(q, {0, 0, 0.5}, {1, 0, 0.5}));  // a tie stays on a
}

TEST(DecimationRules, TargetIsTheOptimumNearTheEdge) {
  // Three perpendicular planes through (0.5, 0.25, 0): the optimum is their corner.
  const Quadric corner = numeric::face_quadric({0, 0, 0}, {1, 0, 0}, {0, 1, 0}) +
                         numeric::face_quadric({0.5, 0, 0}, {0.5, 1, 0}, {0.5, 0, 1}) +
                         numeric::face_quadric({0, 0.25, 0}, {0, 0.25, 1}, {1, 0.25, 0});
  const Vec3 near = unprojected_target(corner, {0, 0, 0}, {1, 0, 0});
  EXPECT_NEAR(near.x, 0.5, 1e-12);
  EXPECT_NEAR(near.y, 0.25, 1e-12);
  EXPECT_NEAR(near.z, 0.0, 1e-12);
  // The same corner seen from a short edge far away: farther from the midpoint than the edge is long,
  // so the best of a, b and the midpoint wins.
  const Vec3 far = unprojected_target(corner, {5, 5, 0}, {5, 5.1, 0});
  EXPECT_EQ(far, (Vec3{5, 5, 0}));
}

TEST(DecimationRules, OptimumExactlyAsFarAsTheEdgeIsLongIsStillTheTarget) {
  // The planes x = 0, y = 0 and z = 0: every entry is exact and the optimum is the origin. The edge from
  // (1, -0.5, 0) to (1, 0.5, 0) has length 1 and its midpoint (1, 0, 0) is at distance 1 from the origin:
  // the boundary of §4.3's "no farther from the midpoint than the edge is long", which still admits the
  // optimum (the best of a, b and the midpoint would be the midpoint).
  const Quadric axes = numeric::face_quadric({0, 0, 0}, {1, 0, 0}, {0, 1, 0}) +
                       numeric::face_quadric({0, 0, 0}, {0, 1, 0}, {0, 0, 1}) +
                       numeric::face_quadric({0, 0, 0}, {0, 0, 1}, {1, 0, 0});
  const Vec3 target = unprojected_target(axes, {1, -0.5, 0}, {1, 0.5, 0});
  EXPECT_EQ(squared_norm(target), 0.0);
  // Just beyond the boundary the midpoint wins.
  EXPECT_EQ(unprojected_target(axes, {1, -0.5, 0}, {1, 0.4375, 0}), (Vec3{1, -0.03125, 0}));
}

TEST(DecimationRules, TargetWithoutOptimumIsTheBestCandidate) {
  const Quadric flat = floor_plane();  // no optimum: a plane
  EXPECT_EQ(unprojected_target(flat, {0, 0, 1}, {1, 0, -0.125}), (Vec3{1, 0, -0.125}));
  EXPECT_EQ(unprojected_target(flat, {0, 0, 1}, {1, 0, -1}), (Vec3{0.5, 0, 0}));  // the midpoint
  EXPECT_EQ(unprojected_target(flat, {0, 0, 1}, {1, 0, 1}), (Vec3{0, 0, 1}));     // a tie: a first
}

TEST(DecimationRules, Cost) {
  const Quadric q = floor_plane();
  EXPECT_EQ(length_term({0, 0, 0}, {0, 3, 4}, 0.5, 1.0), 12.5);
  EXPECT_EQ(length_term({0, 0, 0}, {0, 3, 4}, 0.5, 0.25), 3.125);
  EXPECT_EQ(collapse_cost(q, {0, 0, 2}, {0, 0, 0}, {0, 3, 4}, 0.5, 1.0), 4.0 + 12.5);
  EXPECT_EQ(collapse_cost(q, {0, 0, 2}, {0, 0, 0}, {0, 3, 4}, 0.5, 16.0), 4.0 + 200.0);
  EXPECT_EQ(collapse_cost(q, {7, 7, 0}, {0, 0, 0}, {1, 0, 0}, 0.0, 16.0), 0.0);
}

TEST(DecimationRules, RegularityChange) {
  // 5-5 edge, opposite vertices 7 and 7: before 1 + 1 + 1 + 1, after merged 6 and both 6: 0.
  EXPECT_EQ(regularity_change(5, 5, 7, 7), -4);
  EXPECT_EQ(regularity_change(5, 5, 6, 6), 0);   // 2 before; the opposite vertices fall to 5: 2 after
  EXPECT_EQ(regularity_change(5, 5, 7, 6), -2);  // 2 + 1 before, 0 + 0 + 1 after
  EXPECT_EQ(regularity_change(5, 6, 6, 6), 2);   // 1 before; merged 7 and two 5s: 3
  EXPECT_EQ(regularity_change(6, 5, 7, 7), -2);  // 1 + 2 before; merged 7: 1
  EXPECT_EQ(regularity_change(5, 6, 7, 6), 0);   // symmetric in the endpoints and in the opposite vertices
  EXPECT_EQ(regularity_change(6, 5, 6, 7), 0);
}

TEST(DecimationRules, RegularityFactorIsAPowerOfTwo) {
  EXPECT_EQ(regularity_factor(5, 5, 7, 7, 2), 1.0 / 256.0);  // 4^-4
  EXPECT_EQ(regularity_factor(5, 5, 6, 6, 2), 1.0);
  EXPECT_EQ(regularity_factor(5, 6, 6, 6, 2), 16.0);  // 4^2
  EXPECT_EQ(regularity_factor(5, 6, 6, 6, 1), 4.0);
  EXPECT_EQ(regularity_factor(5, 5, 7, 7, 0), 1.0);  // weight 0: off
  EXPECT_EQ(regularity_factor(5, 5, 7, 7, kMaxRegularityWeight), 0x1p-64);
  EXPECT_EQ(regularity_factor(5, 6, 6, 6, kMaxRegularityWeight), 0x1p32);
}

struct Spot {
  Vec3 position;
  int id = 0;
};

TEST(DecimationRules, PlacementFallsBackToAThenB) {
  const Spot projected{{0, 0, 0}, 0};
  const Spot a{{1, 0, 0}, 1};
  const Spot b{{2, 0, 0}, 2};
  const auto only = [](double x) { return [x](const Vec3& p) { return p.x == x; }; };
  EXPECT_EQ(choose_placement(projected, a, b, false, only(0))->id, 0);
  EXPECT_EQ(choose_placement(projected, a, b, false, only(1))->id, 1);
  EXPECT_EQ(choose_placement(projected, a, b, false, only(2))->id, 2);
  EXPECT_FALSE(choose_placement(projected, a, b, false, only(3)).has_value());
  EXPECT_EQ(choose_placement(projected, a, b, true, only(0))->id, 0);
  EXPECT_FALSE(choose_placement(projected, a, b, true, only(1)).has_value());  // pinned: no fallback
  const auto any = [](const Vec3&) { return true; };
  EXPECT_EQ(choose_placement(projected, a, b, false, any)->id, 0);
  const auto not_projected = [](const Vec3& p) { return p.x != 0; };
  EXPECT_EQ(choose_placement(projected, a, b, false, not_projected)->id, 1);  // a before b
}

TEST(DecimationRules, Flatness) {
  const Vec3 up{0, 0, 1};
  const Vec3 tilted{0, 0.6, 0.8};
  const std::array<Vec3, 3> normals{up, tilted, up};
  EXPECT_TRUE(flat_enough(normals, up, up, 0.8));
  EXPECT_FALSE(flat_enough(normals, up, up, 0.81));
  EXPECT_FALSE(flat_enough(normals, up, tilted, 0.9));  // 0.8 with n2
  const std::array<Vec3, 2> with_zero{up, Vec3{}};
  EXPECT_FALSE(flat_enough(with_zero, up, up, -1.0));
}

TEST(DecimationRules, CanonicalRotation) {
  EXPECT_EQ(canonical(Triangle{3, 1, 2}), (Triangle{1, 2, 3}));
  EXPECT_EQ(canonical(Triangle{2, 3, 1}), (Triangle{1, 2, 3}));
  EXPECT_EQ(canonical(Triangle{1, 3, 2}), (Triangle{1, 3, 2}));
  EXPECT_EQ(canonical(Triangle{3, 2, 1}), (Triangle{1, 3, 2}));
  // Equal smallest elements: the first wins.
  EXPECT_EQ(canonical(Triangle{1, 1, 2}), (Triangle{1, 1, 2}));
  EXPECT_EQ(canonical(Triangle{2, 1, 1}), (Triangle{1, 1, 2}));
  EXPECT_EQ(canonical(Triangle{1, 2, 1}), (Triangle{1, 2, 1}));
}

TEST(DecimationRules, LoopStopsAtTheTarget) {
  DecimateOptions options;
  options.target_faces = 95;
  int collapses = 0;
  const DecimateResult r = run_collapse_loop(
      100, options, [&] { return ++collapses <= 10; }, [] { return std::size_t{0}; });
  EXPECT_EQ(r.stop_reason, kTargetReached);
  EXPECT_EQ(r.collapses, 3U);  // 100 -> 98 -> 96 -> 94
  EXPECT_EQ(r.faces_before, 100U);
  EXPECT_EQ(r.faces_after, 94U);
  EXPECT_EQ(r.flip_passes, 0U);
}

TEST(DecimationRules, LoopFlipsWhenStuckAndStopsWhenAPassFlipsNothing) {
  DecimateOptions options;
  std::vector<int> events;
  int allowed = 2;  // collapses available now
  int passes = 0;
  std::vector<std::size_t> progress;
  options.on_progress = [&](const ProgressUpdate& u) { progress.push_back(u.done); };
  const DecimateResult r = run_collapse_loop(
      20, options,
      [&] {
        if (allowed == 0) return false;
        --allowed;
        return true;
      },
      [&] {
        ++passes;
        if (passes == 1) {
          allowed = 1;  // the pass's flips made one collapse possible
          return std::size_t{3};
        }
        return std::size_t{0};
      });
  EXPECT_EQ(r.stop_reason, kNoFlipPossible);
  EXPECT_EQ(r.collapses, 3U);
  EXPECT_EQ(r.flips, 3U);
  EXPECT_EQ(r.flip_passes, 2U);
  EXPECT_EQ(r.faces_after, 14U);
  EXPECT_EQ(progress, (std::vector<std::size_t>{6}));  // once, at the end
}

}  // namespace
}  // namespace mesh567
