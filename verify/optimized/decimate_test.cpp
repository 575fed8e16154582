// Decimation and enhancement of the optimized pipeline against the reference: on 5-6-7 meshes made by
// converting generated closed meshes of genus 0-10, stress meshes and several components, with random
// targets, random pinned vertices, crease slides on or off, random flatness and regularity weights (off,
// default, strongest), the optimized decimation
// makes the same
// collapses and flips (same output soup bit for bit, same counts, same stop reason); its own checking
// mode (every cached cost against a fresh evaluation after every operation) passes; the result stays
// a valid 5-6-7 mesh of the same Euler characteristic; enhancement then moves every vertex to the
// same bits, with the same guard decisions, crease vertices sliding (generated meshes, boxes whose edge
// vertices are all crease vertices, and CGAL's CAD meshes anchor, joint and u), the length pass's
// collapses and splits (on by default and in half the generated options) the same on both sides, also
// where it collapses crease vertices and free vertices into features (boxes crowded with crease vertices,
// closed meshes at rigidity 0.9), with fixed vertices (corners) kept bitwise and tips (features with fewer
// than two crease edges) moving the same on both sides, within their reach where nothing collapsed (cones
// and generated meshes, and a hand-built cone whose apex's reach refuses a move); and the hand-built fold
// that only a repair flip takes out and cap that only a cap flip takes out (5.5.1) are taken out the same
// way.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>

#include "core/feature_vertices.hpp"
#include "core/remesh_options.hpp"
#include "core/validate.hpp"
#include "optimized/decimate.hpp"
#include "optimized/enhance.hpp"
#include "reference/convert.hpp"
#include "reference/decimate.hpp"
#include "reference/enhance.hpp"
#include "verify/optimized/differential.hpp"
#include "verify/optimized/real_meshes.hpp"
#include "verify/support/brute_force_creases.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/cones.hpp"
#include "verify/support/folded_quad.hpp"
#include "verify/support/mesh_invariants.hpp"
#include "verify/support/sharp_box.hpp"
#include "verify/support/standing_cap.hpp"
#include "verify/support/tip_reach.hpp"

namespace mesh567::optimized {
namespace {

TriangleSoup converted(const TriangleSoup& input) {
  reference::Mesh mesh = reference::to_openmesh(input);
  reference::convert_to_567(mesh);
  return reference::to_soup(mesh);
}

struct Setup {
  TriangleSoup input;     // the original closed mesh
  TriangleSoup mesh;      // its conversion, the decimation input
  std::size_t target = 0;
  double flatness = 0.9;
  double slide = 0.0;
  unsigned regularity = 1;
  std::vector<bool> pinned;
};

Setup generate(const rc::Gen<TriangleSoup>& inputs, bool pin_features) {
  Setup s;
  s.input = *inputs;
  s.mesh = converted(s.input);
  s.target = *rc::gen::inRange<std::size_t>(0, s.mesh.triangles.size() + 1);
  s.flatness = *rc::gen::element(0.9, 0.5, 0.99, -1.0);
  s.slide = *rc::gen::element(0.0, 0.3, 3.0);
  s.regularity = *rc::gen::element(1U, 0U, 2U, kMaxRegularityWeight);
  if (pin_features) {
    s.pinned = feature_vertices(s.input, 0.15);
  } else {
    const auto count = *rc::gen::inRange<std::size_t>(0, s.mesh.positions.size() + 1);
    s.pinned = *rc::gen::container<std::vector<bool>>(count, rc::gen::weightedElement<bool>({{1, true}, {9, false}}));
  }
  return s;
}

// Decimates s.mesh on both sides; returns the first difference, or a broken guarantee.
std::string compare_decimation(const Setup& s, bool check_invariants, TriangleSoup* output = nullptr,
                               DecimateResult* report = nullptr) {
  reference::Mesh ref = reference::to_openmesh(s.mesh);
  reference::DecimateOptions ro;
  ro.target_faces = s.target;
  ro.flip_flatness = s.flatness;
  ro.pinned = s.pinned;
  ro.slide_tolerance = s.slide;
  ro.regularity_weight = s.regularity;
  const reference::DecimateResult rr = reference::decimate(ref, ro);

  HalfEdgeMesh opt = HalfEdgeMesh::from_soup(s.mesh);
  DecimateOptions oo;
  oo.target_faces = s.target;
  oo.flip_flatness = s.flatness;
  oo.pinned = s.pinned;
  oo.slide_tolerance = s.slide;
  oo.regularity_weight = s.regularity;
  oo.check_invariants = check_invariants;
  const DecimateResult orr = decimate(opt, oo);

  const TriangleSoup out = opt.to_soup();
  if (auto d = verify::first_difference(out, reference::to_soup(ref)); !d.empty()) return d;
  if (orr.collapses != rr.collapses || orr.flips != rr.flips || orr.flip_passes != rr.flip_passes ||
      orr.faces_before != rr.faces_before || orr.faces_after != rr.faces_after || orr.stop_reason != rr.stop_reason) {
    return "report differs: " + std::to_string(orr.collapses) + " collapses, " + std::to_string(orr.flips) +
           " flips vs " + std::to_string(rr.collapses) + ", " + std::to_string(rr.flips);
  }
  if (orr.faces_before - orr.faces_after != 2 * orr.collapses) return "face count does not match collapses";
  if (!validate(out).valid) return "output is not a closed manifold";
  if (verify::valence_count_outside_567(out) != 0) return "output is not 5-6-7";
  if (verify::euler_characteristic(out) != verify::euler_characteristic(s.mesh)) return "Euler characteristic changed";
  if (orr.stop_reason == kTargetReached && orr.faces_after > s.target) return "target not reached";
  for (Index v = 0; v < opt.vertex_slots(); ++v) {
    if (v < s.pinned.size() && s.pinned[v] && opt.vertex_live(v) && opt.position(v) != s.mesh.positions[v]) {
      return "pinned vertex " + std::to_string(v) + " moved";
    }
    if (v < s.pinned.size() && s.pinned[v] && !opt.vertex_live(v) && s.slide == 0.0) {
      return "pinned vertex " + std::to_string(v) + " deleted without crease slides";
    }
  }
  if (output != nullptr) *output = out;
  if (report != nullptr) *report = orr;
  return {};
}

RC_GTEST_PROP(OptimizedDecimation, MatchesReferenceOnClosedMeshes, ()) {
  const Setup s = generate(rc::gen::resize(verify::property_size(25), verify::closed_mesh()), false);
  DecimateResult report;
  RC_ASSERT(compare_decimation(s, false, nullptr, &report) == "");
  RC_CLASSIFY(report.collapses > 0, "collapsed");
  RC_CLASSIFY(report.flips > 0, "flipped");
  RC_CLASSIFY(report.stop_reason == kNoFlipPossible, "no flip possible");
}

RC_GTEST_PROP(OptimizedDecimation, MatchesReferenceOnStressMeshes, ()) {
  const Setup s = generate(rc::gen::resize(verify::property_size(25), verify::stress_mesh()), false);
  RC_ASSERT(compare_decimation(s, false) == "");
}

RC_GTEST_PROP(OptimizedDecimation, MatchesReferenceOnAnyMeshWithFeaturesPinned, ()) {
  const Setup s = generate(rc::gen::resize(verify::property_size(25), verify::any_mesh()), true);
  RC_ASSERT(compare_decimation(s, false) == "");
}

RC_GTEST_PROP(OptimizedDecimation, CachedCostsStayFresh, ()) {
  const Setup s = generate(rc::gen::resize(verify::property_size(12), verify::any_mesh()), false);
  RC_ASSERT(compare_decimation(s, true) == "");
}

TEST(OptimizedDecimation, RejectsBadOptions) {
  HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(verify::icosahedron());
  DecimateOptions options;
  options.length_weight = -1.0;
  EXPECT_THROW(decimate(mesh, options), std::invalid_argument);
  options.length_weight = 0.1;
  options.flip_flatness = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(decimate(mesh, options), std::invalid_argument);
}

TEST(OptimizedDecimation, RejectsValencesOutside567) {
  HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(verify::icosahedron());  // valence 5 everywhere: accepted
  EXPECT_NO_THROW(decimate(mesh));
  HalfEdgeMesh octahedron = HalfEdgeMesh::from_soup(verify::octahedron());  // valence 4
  EXPECT_THROW(decimate(octahedron), std::invalid_argument);
}

struct Enhanced {
  EnhanceResult report;
  std::size_t slid = 0;              // crease vertices away from their input positions afterwards
  std::size_t creases_removed = 0;   // crease vertices live after decimation and gone after enhancement
  std::size_t tips_moved = 0;        // tips away from their input positions afterwards
  std::size_t tips_removed = 0;      // tips live after decimation and gone after enhancement
};

// Decimates s.mesh on both sides (the pipeline's vertex numbering, tombstones kept), enhances both over
// s.input at `rigidity` (0.15 unless given) with `options`; returns the first difference. *out gets the
// optimized side's.
std::string compare_enhancement(const Setup& s, const EnhanceOptions& options, Enhanced* out, double rigidity = 0.15) {
  reference::Mesh ref = reference::to_openmesh(s.mesh);
  reference::DecimateOptions ro;
  ro.target_faces = s.target;
  ro.flip_flatness = s.flatness;
  ro.pinned = s.pinned;
  ro.slide_tolerance = s.slide;
  ro.regularity_weight = s.regularity;
  reference::decimate(ref, ro);
  HalfEdgeMesh opt = HalfEdgeMesh::from_soup(s.mesh);
  DecimateOptions oo;
  oo.target_faces = s.target;
  oo.flip_flatness = s.flatness;
  oo.pinned = s.pinned;
  oo.slide_tolerance = s.slide;
  oo.regularity_weight = s.regularity;
  decimate(opt, oo);

  const InputSurface surface(s.input, rigidity);
  std::vector<bool> live_before(opt.vertex_slots());
  for (Index v = 0; v < opt.vertex_slots(); ++v) live_before[v] = opt.vertex_live(v);
  const std::size_t faces_before = opt.live_faces();
  const EnhanceResult rr = reference::enhance(ref, surface, options);
  const EnhanceResult orr = enhance(opt, surface, options);
  if (auto d = verify::first_difference(opt.to_soup(), reference::to_soup(ref)); !d.empty()) return d;
  if (orr != rr) return "enhancement report differs";
  *out = Enhanced{orr};
  // ALGORITHM.md 5.2 and 5.6 on the optimized side, with the roles found by brute force: a fixed vertex
  // (corner) stays, bitwise where it was; a crease vertex or a tip stays or is collapsed (the reference
  // tests hold a crease vertex to its slide domain and every vertex to the input surface); when nothing
  // collapsed, no length-pass placement can have moved a tip, and it is within its reach.
  const verify::BruteForceCreases classes = verify::brute_force_creases(s.input, rigidity);
  std::size_t corners = 0, creases = 0, tips = 0;
  // Only input vertices can be features; the vertices that conversion added have no input position.
  const Index input_vertices = static_cast<Index>(s.input.positions.size());
  for (Index v = 0; v < std::min(input_vertices, static_cast<Index>(live_before.size())); ++v) {
    if (!live_before[v]) continue;
    const bool live = opt.vertex_live(v);
    const bool moved = live && opt.position(v) != s.input.positions[v];
    if (classes.corner(v)) {
      ++corners;
      if (!live) return "fixed vertex " + std::to_string(v) + " deleted";
      if (moved) return "fixed vertex " + std::to_string(v) + " moved";
    } else if (classes.crease(v)) {
      ++creases;
      out->creases_removed += live ? 0U : 1U;
      out->slid += moved ? 1U : 0U;
    } else if (classes.tip(v)) {
      ++tips;
      out->tips_removed += live ? 0U : 1U;
      out->tips_moved += moved ? 1U : 0U;
      if (moved && orr.collapses == 0 && !verify::within_reach_of_tip(opt.position(v), s.input, v, faces_before)) {
        return "tip " + std::to_string(v) + " out of its reach";
      }
    }
  }
  if (orr.fixed_vertices != corners || orr.sliding_vertices != creases || orr.tip_vertices != tips) {
    return "fixed, sliding or tip vertices miscounted";
  }
  if (out->creases_removed + out->tips_removed > orr.collapses) {
    return "more crease vertices and tips gone than collapses";
  }
  return {};
}

EnhanceOptions random_enhance_options() {
  EnhanceOptions options;
  options.iterations = *rc::gen::inRange(0, 12);
  options.speed = *rc::gen::element(0.1, 0.3, 0.5, 1.0);
  options.slide_speed = *rc::gen::element(0.25, 0.1, 0.5, 1.0);
  options.flip_flatness = *rc::gen::element(0.5, 0.9, 0.99);
  options.equalise_lengths = *rc::gen::arbitrary<bool>();
  return options;
}

RC_GTEST_PROP(OptimizedEnhancement, MatchesReference, ()) {
  Setup s = generate(rc::gen::resize(verify::property_size(25), verify::any_mesh()), true);
  RC_ASSERT(compare_decimation(s, false) == "");
  Enhanced enhanced;
  RC_ASSERT(compare_enhancement(s, random_enhance_options(), &enhanced) == "");
  RC_CLASSIFY(enhanced.report.rejected_moves > 0, "some move rejected by the guard");
  RC_CLASSIFY(enhanced.report.flips > 0, "some edge flipped");
  RC_CLASSIFY(enhanced.report.repair_flips > 0, "some inverted face flipped away");
  RC_CLASSIFY(enhanced.report.cap_flips > 0, "some cap flipped away");
  RC_CLASSIFY(enhanced.slid > 0, "crease vertices slid");
  RC_CLASSIFY(enhanced.report.tip_vertices > 0, "has tips");
  RC_CLASSIFY(enhanced.tips_moved > 0, "a tip moved");
  RC_CLASSIFY(enhanced.report.collapses > 0, "some short edge collapsed");
  RC_CLASSIFY(enhanced.report.splits > 0, "some long edge split");
}

// Boxes: every edge vertex is a crease vertex (ALGORITHM.md 5.2), every corner a fixed feature.
RC_GTEST_PROP(OptimizedEnhancement, MatchesReferenceOnSharpBoxes, ()) {
  Setup s = generate(verify::sharp_box(), true);
  RC_ASSERT(compare_decimation(s, false) == "");
  Enhanced enhanced;
  RC_ASSERT(compare_enhancement(s, random_enhance_options(), &enhanced) == "");
  RC_CLASSIFY(enhanced.slid > 0, "crease vertices slid");
  RC_CLASSIFY(enhanced.creases_removed > 0, "a crease vertex collapsed");
  RC_CLASSIFY(enhanced.report.collapses > 0, "some short edge collapsed");
  RC_CLASSIFY(enhanced.report.splits > 0, "some long edge split");
}

// The length pass's feature operations (ALGORITHM.md 5.5.0: a free vertex collapsed into a feature, a
// crease vertex into a feature along a crease edge of the mesh, splits between two features off a crease)
// where they happen most: boxes whose long edges are crowded with crease vertices (rigidity 0.15) and
// generated closed meshes at rigidity 0.9, with the features pinned and the default enhancement (the
// length pass on), the same bits and the same EnhanceResult on both sides. Over the default run's 100
// cases of the boxes a crease vertex is collapsed in at least 7% (the reference's own test measures the
// share; verify/reference/enhance_test.cpp).
TEST(OptimizedEnhancement, MatchesReferenceWhereFeaturesCollapse) {
  for (const bool boxes : {true, false}) {
    std::size_t cases = 0;
    std::size_t creases_removed = 0;
    const bool passed = rc::check(boxes ? "crowded crease boxes" : "closed meshes at rigidity 0.9", [&] {
      const double rigidity = boxes ? 0.15 : 0.9;
      optimized::Setup s;  // qualified: inside a TEST, Setup is gtest's trap for a misspelt SetUp
      s.input = boxes ? *verify::crowded_crease_box() : *rc::gen::resize(verify::property_size(10), verify::closed_mesh());
      s.mesh = converted(s.input);
      s.target = s.input.triangles.size();
      s.pinned = feature_vertices(s.input, rigidity);
      RC_ASSERT(compare_decimation(s, false) == "");
      Enhanced enhanced;
      RC_ASSERT(compare_enhancement(s, {}, &enhanced, rigidity) == "");
      ++cases;
      creases_removed += enhanced.creases_removed > 0 ? 1U : 0U;
      RC_CLASSIFY(enhanced.creases_removed > 0, "a crease vertex collapsed");
      RC_CLASSIFY(enhanced.report.collapses > 0, "some short edge collapsed");
      RC_CLASSIFY(enhanced.report.splits > 0, "some long edge split");
    });
    EXPECT_TRUE(passed);
    ASSERT_GT(cases, 0U);
    const double share = verify::percent(creases_removed, cases);
    std::printf("%s: a crease vertex collapsed in %.0f%% of %zu cases\n", boxes ? "crowded crease boxes" : "closed meshes at 0.9",
                share, cases);
    if (boxes) {
      EXPECT_GE(share, 7.0);
    }
  }
}

// Enhances `mesh` over `surface` with `options` on both sides; expects the same soup bit for bit and the
// same report, and returns the optimized side's.
EnhanceResult expect_same_enhancement(const TriangleSoup& mesh, const InputSurface& surface,
                                      const EnhanceOptions& options) {
  reference::Mesh ref = reference::to_openmesh(mesh);
  HalfEdgeMesh opt = HalfEdgeMesh::from_soup(mesh);
  const EnhanceResult rr = reference::enhance(ref, surface, options);
  const EnhanceResult orr = enhance(opt, surface, options);
  EXPECT_EQ(verify::first_difference(opt.to_soup(), reference::to_soup(ref)), "");
  EXPECT_EQ(orr, rr);
  return orr;
}

// Tips (ALGORITHM.md 5.2) where they are common (verify::inputs_with_tips: cones, generated meshes at
// rigidity 0.15), with the features pinned and random enhancement options (the length pass on in half of
// them): the same bits and report on both sides, every tip counted, within its reach where nothing
// collapsed (compare_enhancement). A tip moves in at least 30% of the cases (measured 56% over the default
// run's 100, 42-52% for seeds 1, 2 and 3).
TEST(OptimizedEnhancement, MatchesReferenceOnTips) {
  std::size_t cases = 0, moved = 0;
  const bool passed = rc::check("inputs with tips", [&] {
    const verify::InputAtRigidity input = *verify::inputs_with_tips();
    optimized::Setup s;  // qualified: inside a TEST, Setup is gtest's trap for a misspelt SetUp
    s.input = input.soup;
    s.mesh = converted(s.input);
    s.target = s.input.triangles.size();
    s.pinned = feature_vertices(s.input, input.rigidity);
    RC_ASSERT(compare_decimation(s, false) == "");
    Enhanced enhanced;
    RC_ASSERT(compare_enhancement(s, random_enhance_options(), &enhanced, input.rigidity) == "");
    RC_CLASSIFY(enhanced.tips_moved > 0, "a tip moved");
    RC_CLASSIFY(enhanced.tips_removed > 0, "a tip collapsed");
    ++cases;
    moved += enhanced.tips_moved > 0 ? 1U : 0U;
  });
  EXPECT_TRUE(passed);
  ASSERT_GT(cases, 0U);
  const double share = verify::percent(moved, cases);
  std::printf("inputs with tips: a tip moved in %.0f%% of %zu cases\n", share, cases);
  EXPECT_GE(share, 30.0);
}

// verify/support/cones.hpp's lopsided cone, whose apex, a tip, relaxation pulls within its reach at speed
// 0.5 and beyond it at speed 1 (verify/reference/enhance_test.cpp shows which): the same bits and report on
// both sides after one iteration and after the default 15, without the length pass and with it.
TEST(OptimizedEnhancement, TipReachMatchesReference) {
  const verify::LopsidedCone cone = verify::lopsided_cone(0.25);
  const InputSurface surface(cone.input, cone.kRigidity);
  for (const double speed : {0.5, 1.0}) {
    for (const int iterations : {1, EnhanceOptions{}.iterations}) {
      for (const bool equalise_lengths : {false, true}) {
        SCOPED_TRACE(testing::Message() << "speed " << speed << ", " << iterations << " iterations, length pass "
                                        << equalise_lengths);
        EnhanceOptions options;
        options.speed = speed;
        options.iterations = iterations;
        options.equalise_lengths = equalise_lengths;
        EXPECT_EQ(expect_same_enhancement(cone.mesh, surface, options).tip_vertices, 1U);
      }
    }
  }
}

// verify/support/folded_quad: the one fold only a repair flip takes out, on both sides with no vertex
// moving (speed 0, no length pass).
TEST(OptimizedEnhancement, RepairFlipMatchesReference) {
  const verify::FoldedQuad folded = verify::folded_quad();
  EnhanceOptions still;
  still.speed = 0.0;
  still.slide_speed = 0.0;
  still.iterations = 2;
  still.equalise_lengths = false;
  EXPECT_EQ(expect_same_enhancement(folded.mesh, InputSurface(folded.input, -1.5), still).repair_flips, 1U);
}

// verify/support/standing_cap: the cap only a cap flip takes out, and its squat variant, whose cap flip
// the flatness against the face that is not a cap refuses, on both sides with no vertex moving (speed 0,
// no length pass).
TEST(OptimizedEnhancement, CapFlipMatchesReference) {
  for (const bool squat : {false, true}) {
    SCOPED_TRACE(squat ? "squat" : "standing");
    const verify::StandingCap standing = verify::standing_cap(squat);
    EnhanceOptions still;
    still.speed = 0.0;
    still.slide_speed = 0.0;
    still.iterations = 1;
    still.equalise_lengths = false;
    still.flip_flatness = verify::kStandingCapFlatness;
    const EnhanceResult orr = expect_same_enhancement(standing.mesh, InputSurface(standing.mesh, -1.5), still);
    EXPECT_EQ(orr.cap_flips, squat ? 0U : 1U);
    EXPECT_EQ(orr.flips, orr.cap_flips);
  }
}

// CGAL's CAD meshes, where most vertices are crease vertices, through the pipeline's phases with its
// defaults: the same bits, and crease vertices leave their input positions.
TEST(OptimizedEnhancement, MatchesReferenceOnCadMeshes) {
  const auto meshes = verify::real_meshes(MESH567_REAL_MESH_DIR, 3000);
  std::size_t tried = 0;
  for (const auto& [name, soup] : meshes) {
    if (name != "anchor.off" && name != "joint.off" && name != "u.off") continue;
    SCOPED_TRACE(name);
    ++tried;
    optimized::Setup s;  // qualified: inside a TEST, Setup is gtest's trap for a misspelt SetUp
    s.input = soup;
    s.mesh = converted(soup);
    s.target = soup.triangles.size();
    s.slide = RemeshOptions{}.feature_slide;
    s.pinned = feature_vertices(soup, 0.15);
    ASSERT_EQ(compare_decimation(s, false), "");
    Enhanced enhanced;
    ASSERT_EQ(compare_enhancement(s, {}, &enhanced), "");
    EXPECT_GT(enhanced.report.sliding_vertices, enhanced.report.fixed_vertices);
    EXPECT_GT(enhanced.slid, enhanced.report.sliding_vertices / 4);
    std::cout << name << ": " << enhanced.slid << " of " << enhanced.report.sliding_vertices
              << " crease vertices slid, " << enhanced.tips_moved << " of " << enhanced.report.tip_vertices
              << " tips moved, " << enhanced.report.fixed_vertices << " fixed, "
              << enhanced.report.repair_flips << " repair flips, " << enhanced.report.collapses << " collapses, "
              << enhanced.report.splits << " splits\n";
  }
  if (tried == 0) GTEST_SKIP() << "MESH567_REAL_MESH_DIR not set or without anchor, joint, u";
}

}  // namespace
}  // namespace mesh567::optimized
