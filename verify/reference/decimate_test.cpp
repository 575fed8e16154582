// 5-6-7-preserving decimation: the mesh stays valid and 5-6-7 after every collapse and flip (checking
// mode), topology is kept, the stop reason is true, pinned vertices stay put, every vertex stays on the
// surface it started on, the result depends on vertex indices and positions only, not on OpenMesh's
// face or edge numbering, and the regularity factor leaves more valence-6 vertices behind.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <utility>

#include "core/feature_vertices.hpp"
#include "core/validate.hpp"
#include "reference/decimate.hpp"
#include "reference/convert.hpp"
#include "reference/enhance.hpp"
#include "reference/subdivide.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "core/generate/editable_mesh.hpp"
#include "verify/support/mesh_invariants.hpp"
#include "verify/support/surface_distance.hpp"

namespace mesh567::reference {
namespace {

//! The icosahedron with every face split 1-to-4 `levels` times and projected onto the unit sphere:
//! 12 vertices of valence 5, all others 6.
TriangleSoup icosphere(int levels) {
  TriangleSoup soup = verify::icosahedron();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<VertexIndex, VertexIndex>, VertexIndex> midpoint;
    const auto split = [&](VertexIndex a, VertexIndex b) {
      const auto key = std::minmax(a, b);
      const auto [it, inserted] = midpoint.try_emplace(key, static_cast<VertexIndex>(soup.positions.size()));
      if (inserted) {
        const Vec3 m = (soup.positions[a] + soup.positions[b]) * 0.5;
        soup.positions.push_back(m / norm(m));
      }
      return it->second;
    };
    std::vector<Triangle> finer;
    for (const Triangle& t : soup.triangles) {
      const VertexIndex ab = split(t[0], t[1]);
      const VertexIndex bc = split(t[1], t[2]);
      const VertexIndex ca = split(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({ab, t[1], bc});
      finer.push_back({ca, bc, t[2]});
      finer.push_back({ab, bc, ca});
    }
    soup.triangles = std::move(finer);
  }
  return soup;
}

using verify::euler_characteristic;
using verify::valence_count_outside_567;

//! A random closed 5-6-7 mesh: a valence-5/6 icosphere or an all-6 torus, then random flips that keep
//! every valence in 5..7 and the geometry unfolded (EditableMesh's legality).
rc::Gen<TriangleSoup> mesh_567() {
  return rc::gen::exec([] {
    const bool sphere = *rc::gen::arbitrary<bool>();
    const TriangleSoup base = sphere ? icosphere(*rc::gen::inRange(1, 3))
                                     : verify::torus(*rc::gen::inRange(12, 40), *rc::gen::inRange(8, 16));
    generate::EditableMesh mesh(base);
    std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
    const int attempts = *rc::gen::inRange(0, static_cast<int>(base.triangles.size()) * 2);
    for (int i = 0; i < attempts; ++i) {
      const std::uint32_t f = mesh.random_face(rng);
      const auto [u, v] = mesh.edge_of(f, static_cast<int>(rng() % 3));
      const Triangle& near = mesh.face(f);
      const Triangle& far = mesh.face(mesh.face_of(v, u));
      const VertexIndex w = near[0] + near[1] + near[2] - u - v;
      const VertexIndex x = far[0] + far[1] + far[2] - u - v;
      if (mesh.one_ring(u).size() < 6 || mesh.one_ring(v).size() < 6) continue;
      if (mesh.one_ring(w).size() > 6 || mesh.one_ring(x).size() > 6) continue;
      if (mesh.can_flip(u, v)) mesh.flip(u, v);
    }
    return mesh.to_soup();
  });
}

using DecimateRun = verify::PhaseRun<DecimateResult>;

DecimateRun decimate_soup(const TriangleSoup& input, const DecimateOptions& options) {
  return verify::run_phase(input, [&](Mesh& mesh) { return decimate(mesh, options); });
}

//! The first broken promise of a run (ALGORITHM.md 4.7), or the empty string.
std::string run_problem(const TriangleSoup& input, const DecimateOptions& options, const DecimateRun& run) {
  const DecimateResult& r = run.result;
  if (r.faces_before != input.triangles.size()) return "faces_before is not the input's face count";
  if (r.faces_after != run.output.triangles.size()) return "faces_after is not the output's face count";
  if (r.faces_after > r.faces_before || r.faces_before - r.faces_after != 2 * r.collapses) {
    return "each collapse must remove exactly two faces";
  }
  if (!validate(run.output).valid) return "output is not a valid closed manifold";
  if (valence_count_outside_567(run.output) != 0U) return "output is not 5-6-7";
  if (euler_characteristic(run.output) != euler_characteristic(input)) return "Euler characteristic changed";
  // The default surface is the input itself: every placement is projected onto it (ALGORITHM.md 4.3).
  if (!verify::positions_off_surface(run.output, input).empty()) return "a vertex left the surface";
  if (r.stop_reason == kTargetReached) {
    if (r.faces_after > options.target_faces) return "target_reached above the target";
  } else if (r.stop_reason == kNoFlipPossible) {
    if (r.faces_after <= options.target_faces) return "no_flip_possible although the target was reached";
    if (r.flip_passes == 0U) return "no_flip_possible without a flip pass";
  } else {
    return "unknown stop reason " + r.stop_reason;
  }
  return {};
}

RC_GTEST_PROP(Decimate, CheckedRunKeeps567ValidityAndTopology, ()) {
  const TriangleSoup input = *mesh_567();
  DecimateOptions options;
  options.target_faces = static_cast<std::size_t>(*rc::gen::inRange(0, static_cast<int>(input.triangles.size())));
  // Coarse generated meshes are rarely flat enough for the default threshold; lower ones exercise flips.
  options.flip_flatness = *rc::gen::element(0.9, 0.5, -1.0);
  options.check_invariants = true;
  const DecimateRun run = decimate_soup(input, options);
  RC_ASSERT(run_problem(input, options, run) == "");
  RC_TAG(run.result.stop_reason, run.result.collapses > 0U, run.result.flips > 0U);
}

RC_GTEST_PROP(Decimate, ResultDependsOnVertexIndicesAndPositionsOnly, ()) {
  const TriangleSoup input = *mesh_567();
  DecimateOptions options;
  options.target_faces = input.triangles.size() / 4;
  // Same faces, different face order and first corners: OpenMesh numbers faces, edges and halfedges
  // differently, which must not change a single bit of the result.
  TriangleSoup shuffled = input;
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  std::shuffle(shuffled.triangles.begin(), shuffled.triangles.end(), rng);
  for (Triangle& t : shuffled.triangles) std::rotate(t.begin(), t.begin() + static_cast<long>(rng() % 3), t.end());
  const DecimateRun a = decimate_soup(input, options);
  const DecimateRun b = decimate_soup(shuffled, options);
  RC_ASSERT(a.output == b.output);
  RC_ASSERT(a.result.collapses == b.result.collapses);
  RC_ASSERT(a.result.flips == b.result.flips);
}

RC_GTEST_PROP(Decimate, PinnedVerticesSurviveUnmoved, ()) {
  const TriangleSoup input = *mesh_567();
  DecimateOptions options;
  options.pinned.resize(input.positions.size());
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  for (std::size_t i = 0; i < options.pinned.size(); ++i) options.pinned[i] = rng() % 4 == 0;
  options.check_invariants = true;
  Mesh mesh = to_openmesh(input);
  const DecimateResult result = decimate(mesh, options);
  RC_CLASSIFY(result.collapses > 0U, "collapsed");
  for (std::size_t i = 0; i < options.pinned.size(); ++i) {
    if (!options.pinned[i]) continue;
    const Mesh::VertexHandle v(static_cast<int>(i));
    RC_ASSERT(!mesh.status(v).deleted());
    RC_ASSERT(to_vec3(mesh.point(v)) == input.positions[i]);
  }
}

// Crease slides (ALGORITHM.md 4.3 rule 3) may delete pinned vertices, but only into pinned neighbours that
// stay where they are: with every vertex pinned, the live ones are exactly at their input positions and
// every collapse was a slide.
RC_GTEST_PROP(Decimate, CreaseSlidesMergePinnedVerticesWithoutMovingThem, ()) {
  const TriangleSoup input = *mesh_567();
  DecimateOptions options;
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  const bool all_pinned = *rc::gen::arbitrary<bool>();
  options.pinned.resize(input.positions.size());
  for (std::size_t i = 0; i < options.pinned.size(); ++i) options.pinned[i] = all_pinned || rng() % 2 == 0;
  options.slide_tolerance = *rc::gen::element(0.3, 3.0, 1e9);
  options.flip_flatness = *rc::gen::element(0.9, -1.0);
  options.check_invariants = true;
  Mesh mesh = to_openmesh(input);
  const DecimateResult result = decimate(mesh, options);
  std::size_t deleted_pinned = 0;
  for (std::size_t i = 0; i < options.pinned.size(); ++i) {
    if (!options.pinned[i]) continue;
    const Mesh::VertexHandle v(static_cast<int>(i));
    if (mesh.status(v).deleted()) {
      ++deleted_pinned;
      continue;
    }
    RC_ASSERT(to_vec3(mesh.point(v)) == input.positions[i]);
  }
  if (all_pinned) RC_ASSERT(deleted_pinned == result.collapses);
  RC_CLASSIFY(deleted_pinned > 0, "slid");
  const TriangleSoup output = to_soup(mesh);
  RC_ASSERT(validate(output).valid);
  RC_ASSERT(valence_count_outside_567(output) == 0U);
}

TEST(Decimate, IcosahedronAdmitsNoCollapseAndNoFlip) {
  // Every vertex has valence 5: a collapse would drop the opposite vertices to 4, a flip its endpoints.
  DecimateOptions options;
  options.check_invariants = true;
  const DecimateRun run = decimate_soup(verify::icosahedron(), options);
  EXPECT_EQ(run.result.stop_reason, kNoFlipPossible);
  EXPECT_EQ(run.result.collapses, 0U);
  EXPECT_EQ(run.result.flips, 0U);
  EXPECT_EQ(run.result.flip_passes, 1U);
  EXPECT_EQ(run.output, to_soup(to_openmesh(verify::icosahedron())));
}

TEST(Decimate, RegularTorusNeedsFlipsBeforeItsFirstCollapse) {
  // All valences are 6, so no edge is 5-5 or 5-6 until a flip makes two valence-5 vertices. Fine enough
  // (15 degrees between neighbouring quads) for the flatness test to allow flips.
  const TriangleSoup torus = verify::torus(48, 24);
  DecimateOptions one_collapse;
  one_collapse.target_faces = torus.triangles.size() - 2;
  const DecimateRun first = decimate_soup(torus, one_collapse);
  EXPECT_EQ(first.result.flip_passes, 1U);
  EXPECT_GT(first.result.flips, 0U);
  EXPECT_EQ(first.result.collapses, 1U);

  DecimateOptions all_the_way;
  all_the_way.check_invariants = true;
  const DecimateRun run = decimate_soup(torus, all_the_way);
  EXPECT_EQ(run_problem(torus, all_the_way, run), "");
  EXPECT_EQ(run.result.stop_reason, kNoFlipPossible);
  EXPECT_GT(run.result.collapses, 0U);
}

TEST(Decimate, TargetAlreadyMetChangesNothing) {
  const TriangleSoup sphere = icosphere(2);
  DecimateOptions options;
  options.target_faces = sphere.triangles.size();
  const DecimateRun run = decimate_soup(sphere, options);
  EXPECT_EQ(run.result.stop_reason, kTargetReached);
  EXPECT_EQ(run.result.collapses, 0U);
  EXPECT_EQ(run.output, to_soup(to_openmesh(sphere)));
}

TEST(Decimate, RejectsValenceOutside567) {
  // The octahedron's vertices all have valence 4.
  Mesh mesh = to_openmesh(verify::octahedron());
  EXPECT_THROW(decimate(mesh), std::invalid_argument);
}

TEST(Decimate, RejectsNegativeLengthWeightAndNonFiniteFlatness) {
  Mesh mesh = to_openmesh(icosphere(1));
  DecimateOptions negative;
  negative.length_weight = -1.0;
  EXPECT_THROW(decimate(mesh, negative), std::invalid_argument);
  DecimateOptions not_finite;
  not_finite.flip_flatness = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(decimate(mesh, not_finite), std::invalid_argument);
}

TEST(Decimate, SubdividedMeshShrinksBackQuickly) {
  // The pipeline's situation: a 1-to-9 subdivided 5-6-7 mesh (many coplanar faces) decimated back to
  // about its size before subdivision.
  const TriangleSoup coarse = icosphere(4);
  Mesh mesh = to_openmesh(coarse);
  SubdivideOptions subdivide_options;
  subdivide_options.force = true;
  subdivide_1_to_9(mesh, subdivide_options);
  const TriangleSoup fine = to_soup(mesh);
  DecimateOptions options;
  options.target_faces = coarse.triangles.size();
  const auto start = std::chrono::steady_clock::now();
  const DecimateResult result = decimate(mesh, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("seconds", std::to_string(seconds));
  const TriangleSoup output = to_soup(mesh);
  EXPECT_TRUE(validate(output).valid);
  EXPECT_EQ(valence_count_outside_567(output), 0U);
  EXPECT_EQ(euler_characteristic(output), 2);
  EXPECT_EQ(result.faces_before, fine.triangles.size());
  EXPECT_EQ(result.stop_reason, kTargetReached) << result.faces_after << " faces left";
  std::printf("decimated %zu -> %zu faces: %zu collapses, %zu flips in %zu passes, %.2f s\n",
              result.faces_before, result.faces_after, result.collapses, result.flips, result.flip_passes,
              seconds);
}

TEST(Decimate, ConvertedMeshesComeBackNearTheirInputSize) {
  // Conversion multiplies the face count by about 9 (1-to-9 subdivision); decimation pins the input's
  // feature vertices, as the pipeline does. The bipyramid's two valence-30 apices leave regions too
  // sharp for flips, so it stops short of the input size there, but not far from it (1.97 times its 60
  // faces with the regularity factor of ALGORITHM.md 4.3, 4.07 times without); the voxel pretzels reach
  // it.
  for (const TriangleSoup& input : {verify::pretzel(2, 2), verify::pretzel(3, 3), verify::bipyramid(30)}) {
    Mesh mesh = to_openmesh(input);
    convert_to_567(mesh);
    DecimateOptions options;
    options.target_faces = input.triangles.size();
    options.pinned = feature_vertices(input, 0.15);
    const DecimateResult result = decimate(mesh, options);
    const TriangleSoup output = to_soup(mesh);
    EXPECT_TRUE(validate(output).valid);
    EXPECT_EQ(valence_count_outside_567(output), 0U);
    EXPECT_EQ(euler_characteristic(output), euler_characteristic(input));
    EXPECT_LE(2 * result.faces_after, 9 * input.triangles.size()) << result.faces_before << " converted faces";
    std::printf("input %zu faces, converted %zu, decimated %zu: %zu collapses, %zu flips in %zu passes, %s\n",
                input.triangles.size(), result.faces_before, result.faces_after, result.collapses, result.flips,
                result.flip_passes, result.stop_reason.c_str());
  }
}

TEST(Decimate, RegularityWeightLeavesMoreValenceSix) {
  // The regularity factor (ALGORITHM.md 4.3) is what makes decimation leave valence 6 behind: the same
  // converted mesh decimated to its input size with the default k = 1 has a far larger share of
  // valence-6 vertices than with k = 0, with the same guarantees.
  const TriangleSoup input = verify::pretzel(2, 2);
  Mesh converted_mesh = to_openmesh(input);
  convert_to_567(converted_mesh);
  const TriangleSoup converted = to_soup(converted_mesh);
  std::array<double, 2> share6{};
  for (const unsigned weight : {0U, 1U}) {
    DecimateOptions options;
    options.target_faces = input.triangles.size();
    options.regularity_weight = weight;
    const DecimateRun run = decimate_soup(converted, options);
    EXPECT_EQ(run_problem(converted, options, run), "");
    share6[weight] = static_cast<double>(verify::valence_counts(run.output)[6]) /
                         static_cast<double>(run.output.positions.size());
    std::printf("regularity weight %u: %zu faces, %.0f%% of the vertices of valence 6\n", weight,
                run.result.faces_after, 100.0 * share6[weight]);
  }
  EXPECT_GT(share6[1], share6[0] + 0.15);
}

TEST(Decimate, CheckedRunOnEverySmallConvertedMesh) {
  // Small closed meshes of genus 0..2 with valences from 3 to 19, converted to 5-6-7 and decimated
  // towards their input size in checking mode. Enumerated rather than sampled: checking mode does O(E)
  // work after every operation, and these few shapes already reach every conversion pattern.
  std::vector<TriangleSoup> inputs{verify::tetrahedron(), verify::octahedron(), verify::icosahedron()};
  for (int k = 3; k < 20; k += 2) inputs.push_back(verify::bipyramid(k));
  for (int k = 1; k < 4; ++k) inputs.push_back(verify::ellipsoid(k));
  for (int k = 3; k < 6; ++k) inputs.push_back(verify::torus(k + 1, k));
  for (int g = 0; g < 3; ++g) inputs.push_back(verify::pretzel(g, 1));
  for (const TriangleSoup& input : inputs) {
    Mesh mesh = to_openmesh(input);
    convert_to_567(mesh);
    const TriangleSoup converted = to_soup(mesh);
    DecimateOptions options;
    options.target_faces = input.triangles.size();
    options.check_invariants = true;
    DecimateRun run;
    run.result = decimate(mesh, options);
    run.output = to_soup(mesh);
    EXPECT_EQ(run_problem(converted, options, run), "") << input.triangles.size() << "-face input";
    EXPECT_EQ(euler_characteristic(run.output), euler_characteristic(input));
  }
}

#ifdef MESH567_SOAK
TEST(Decimate, PipelineSizedConvertedMeshFinishes) {
  // About the pipeline's worst case: a converted mesh near 180K faces decimated towards its input size.
  const TriangleSoup input = verify::pretzel(4, 5);
  Mesh mesh = to_openmesh(input);
  convert_to_567(mesh);
  DecimateOptions options;
  options.target_faces = input.triangles.size();
  const auto start = std::chrono::steady_clock::now();
  const DecimateResult result = decimate(mesh, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const TriangleSoup output = to_soup(mesh);
  EXPECT_TRUE(validate(output).valid);
  EXPECT_EQ(valence_count_outside_567(output), 0U);
  std::printf("input %zu faces, converted %zu, decimated %zu: %zu collapses, %zu flips in %zu passes, %s, %.2f s\n",
              input.triangles.size(), result.faces_before, result.faces_after, result.collapses, result.flips,
              result.flip_passes, result.stop_reason.c_str(), seconds);
}
#endif

}  // namespace
}  // namespace mesh567::reference
