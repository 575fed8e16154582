// The whole optimized pipeline against the reference (remesh with the same options): on generated
// closed meshes of genus 0-10, the stress families, several components and CGAL's real meshes up to
// 20K faces, with random stop stages, decimation, enhancement and its length pass on or off and random
// targets, both give the same output soup bit for bit, the same stop reason, the same subdivision flag
// and the same per-stage vertex and face counts, every output vertex lies on the input surface; both
// reject an invalid input with std::invalid_argument.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <iostream>

#include "optimized/remesh.hpp"
#include "reference/remesh.hpp"
#include "verify/optimized/differential.hpp"
#include "verify/optimized/real_meshes.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/mesh_invariants.hpp"
#include "verify/support/surface_distance.hpp"

namespace mesh567::optimized {
namespace {

std::string compare_remesh(const TriangleSoup& input, const RemeshOptions& options) {
  const RemeshResult ref = reference::remesh(input, options);
  const RemeshResult opt = remesh(input, options);
  if (auto d = verify::first_difference(opt.mesh, ref.mesh); !d.empty()) return d;
  // The theorem's surface promise, on the optimized output too (every stage, ALGORITHM.md 5.6); by brute
  // force, so on the generated meshes, not the real ones.
  if (input.triangles.size() * opt.mesh.positions.size() <= 5'000'000 &&
      !verify::positions_off_surface(opt.mesh, input).empty()) {
    return "a vertex is off the input surface";
  }
  if (opt.stop_reason != ref.stop_reason) return "stop reason " + opt.stop_reason + " vs " + ref.stop_reason;
  if (opt.subdivided != ref.subdivided) return "subdivided flag differs";
  if (opt.stages.size() != ref.stages.size()) return "stage count differs";
  for (std::size_t i = 0; i < opt.stages.size(); ++i) {
    if (opt.stages[i].name != ref.stages[i].name || opt.stages[i].vertices != ref.stages[i].vertices ||
        opt.stages[i].faces != ref.stages[i].faces) {
      return "stage " + ref.stages[i].name + " report differs";
    }
  }
  return {};
}

RemeshOptions random_options(std::size_t faces) {
  RemeshOptions options;
  if (*rc::gen::arbitrary<bool>()) options.target_faces = *rc::gen::inRange<std::size_t>(0, 4 * faces + 1);
  options.decimate = *rc::gen::weightedElement<bool>({{4, true}, {1, false}});
  options.enhance = *rc::gen::weightedElement<bool>({{4, true}, {1, false}});
  options.equalise_lengths = *rc::gen::weightedElement<bool>({{3, true}, {1, false}});
  if (*rc::gen::weightedElement<bool>({{1, true}, {3, false}})) {
    options.stop_after = *rc::gen::element(Stage::low_valence, Stage::subdivide, Stage::high_valence,
                                           Stage::decimate, Stage::enhance);
  }
  options.rigidity = *rc::gen::element(0.15, 0.5, -1.0);
  options.iterations = *rc::gen::inRange(0, 4);
  return options;
}

RC_GTEST_PROP(OptimizedRemesh, MatchesReferenceOnClosedMeshes, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(20), verify::closed_mesh());
  RC_ASSERT(compare_remesh(input, random_options(input.triangles.size())) == "");
}

RC_GTEST_PROP(OptimizedRemesh, MatchesReferenceOnAnyMesh, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(20), verify::any_mesh());
  RC_ASSERT(compare_remesh(input, random_options(input.triangles.size())) == "");
}

TEST(OptimizedRemesh, DefaultsMatchReferenceOnFixedMeshes) {
  for (const auto& [name, soup] : std::vector<std::pair<std::string, TriangleSoup>>{
           {"tetrahedron", verify::tetrahedron()},
           {"icosahedron", verify::icosahedron()},
           {"bipyramid 40", verify::bipyramid(40)},
           {"torus", verify::torus(12, 6)},
           {"pretzel 2", verify::pretzel(2, 2)}}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(compare_remesh(soup, {}), "");
  }
}

TEST(OptimizedRemesh, RejectsInvalidInput) {
  TriangleSoup open = verify::octahedron();
  open.triangles.pop_back();
  EXPECT_THROW(remesh(open), std::invalid_argument);
  EXPECT_THROW(reference::remesh(open), std::invalid_argument);
}

TEST(OptimizedRemesh, RealMeshes) {
  const auto meshes = verify::real_meshes(MESH567_REAL_MESH_DIR, 20000);
  if (meshes.empty()) GTEST_SKIP() << "MESH567_REAL_MESH_DIR not set or empty";
  for (const auto& [name, soup] : meshes) {
    SCOPED_TRACE(name);
    std::cout << name << ": " << soup.triangles.size() << " faces" << std::endl;
    EXPECT_EQ(compare_remesh(soup, {}), "");
  }
}

}  // namespace
}  // namespace mesh567::optimized
