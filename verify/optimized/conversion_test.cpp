// Phases 1-3 of the optimized pipeline against the reference, phase by phase and together: on Platonic
// solids, bipyramids, generated closed meshes of genus 0-10, the stress families, several components
// and CGAL's real meshes up to 20K faces, each phase gives the reference's soup bit for bit (vertex
// count, positions in order, faces) and the same report (provenance, pivots, counts). The phase
// theorems hold for the optimized output on its own: valence >= 5 after phase 1, 5-6-7 after phase 3,
// the Euler characteristic kept, and each pivot of valence h split into floor((h - 2) / 3) - 1 new
// valence-7 vertices.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "optimized/convert.hpp"
#include "reference/convert.hpp"
#include "verify/optimized/differential.hpp"
#include "verify/optimized/real_meshes.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/fanned_box.hpp"
#include "verify/support/stress_meshes.hpp"
#include "verify/support/mesh_invariants.hpp"

namespace mesh567::optimized {
namespace {

// Runs each phase on both implementations, starting each phase from the reference's previous output,
// and returns the first disagreement or broken theorem.
std::string compare_conversion(const TriangleSoup& input, bool force_subdivision) {
  reference::Mesh ref = reference::to_openmesh(input);
  HalfEdgeMesh opt = HalfEdgeMesh::from_soup(input);

  const reference::LowValenceResult ref_low = reference::remove_low_valence(ref);
  const LowValenceResult opt_low = remove_low_valence(opt);
  const TriangleSoup after_low = reference::to_soup(ref);
  if (auto d = verify::first_difference(opt.to_soup(), after_low); !d.empty()) return "low valence: " + d;
  if (opt_low.valence3_replaced != ref_low.valence3_replaced || opt_low.valence4_replaced != ref_low.valence4_replaced ||
      opt_low.faces_after != ref_low.faces_after || opt_low.provenance.size() != ref_low.provenance.size()) {
    return "low valence: report differs";
  }
  for (std::size_t i = 0; i < opt_low.provenance.size(); ++i) {
    if (opt_low.provenance[i].host != ref_low.provenance[i].host ||
        opt_low.provenance[i].bary != ref_low.provenance[i].bary) {
      return "low valence: provenance of new vertex " + std::to_string(i) + " differs";
    }
  }
  for (const auto& n : verify::one_rings(after_low)) {
    if (n.size() < 5) return "low valence: a vertex has valence " + std::to_string(n.size());
  }

  opt = HalfEdgeMesh::from_soup(after_low);
  const reference::SubdivideResult ref_sub = reference::subdivide_1_to_9(ref, {force_subdivision});
  const SubdivideResult opt_sub = subdivide_1_to_9(opt, {force_subdivision});
  const TriangleSoup after_sub = reference::to_soup(ref);
  if (auto d = verify::first_difference(opt.to_soup(), after_sub); !d.empty()) return "subdivide: " + d;
  if (opt_sub.ran != ref_sub.ran || opt_sub.vertices_added != ref_sub.vertices_added ||
      opt_sub.faces_after != ref_sub.faces_after) {
    return "subdivide: report differs";
  }
  if (opt.validate() != "") return "subdivide: " + opt.validate();

  opt = HalfEdgeMesh::from_soup(after_sub);
  const reference::HighValenceResult ref_high = reference::remove_high_valence(ref);
  const HighValenceResult opt_high = remove_high_valence(opt);
  const TriangleSoup after_high = reference::to_soup(ref);
  const TriangleSoup opt_after_high = opt.to_soup();
  if (auto d = verify::first_difference(opt_after_high, after_high); !d.empty()) return "high valence: " + d;
  if (opt_high.pivots.size() != ref_high.pivots.size() || opt_high.faces_after != ref_high.faces_after ||
      opt_high.vertices_added != ref_high.vertices_added) {
    return "high valence: report differs";
  }
  for (std::size_t i = 0; i < opt_high.pivots.size(); ++i) {
    const PivotSplit& o = opt_high.pivots[i];
    const reference::PivotSplit& r = ref_high.pivots[i];
    if (o.pivot != r.pivot || o.input_valence != r.input_valence || o.arc_start != r.arc_start ||
        !std::equal(o.new_vertices.begin(), o.new_vertices.end(), r.new_vertices.begin(), r.new_vertices.end())) {
      return "high valence: pivot " + std::to_string(i) + " differs";
    }
  }
  if (verify::euler_characteristic(opt_after_high) != verify::euler_characteristic(input)) return "Euler characteristic changed";
  if (opt_sub.ran) {
    const auto n = verify::one_rings(opt_after_high);
    for (std::size_t v = 0; v < n.size(); ++v) {
      if (n[v].size() < 5 || n[v].size() > 7) return "vertex " + std::to_string(v) + " outside 5-7";
    }
    for (const PivotSplit& p : opt_high.pivots) {
      if (p.new_vertices.size() != static_cast<std::size_t>((p.input_valence - 2) / 3 - 1)) return "wrong split count";
      for (const Index u : p.new_vertices) {
        if (n[u].size() != 7) return "new vertex " + std::to_string(u) + " is not valence 7";
      }
    }
  }
  return {};
}

// The whole of phases 1-3 in one call on each side, from the input.
std::string compare_convert(const TriangleSoup& input) {
  reference::Mesh ref = reference::to_openmesh(input);
  HalfEdgeMesh opt = HalfEdgeMesh::from_soup(input);
  reference::convert_to_567(ref);
  convert_to_567(opt);
  if (opt.validate() != "") return opt.validate();
  return verify::first_difference(opt.to_soup(), reference::to_soup(ref));
}

TEST(OptimizedConversion, FixedMeshes) {
  for (const auto& [name, soup] : verify::stress_meshes()) {
    SCOPED_TRACE(name);
    EXPECT_EQ(compare_conversion(soup, false), "");
    EXPECT_EQ(compare_conversion(soup, true), "");
    EXPECT_EQ(compare_convert(soup), "");
  }
}

RC_GTEST_PROP(OptimizedConversion, PhasesMatchReferenceOnClosedMeshesOfAnyGenus, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(30), verify::closed_mesh());
  RC_ASSERT(compare_conversion(input, *rc::gen::arbitrary<bool>()) == "");
}

RC_GTEST_PROP(OptimizedConversion, PhasesMatchReferenceOnStressMeshes, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(30), verify::stress_mesh());
  RC_ASSERT(compare_conversion(input, *rc::gen::arbitrary<bool>()) == "");
}

// Pivots inside creases, where the arc start moves (ALGORITHM.md §3.5).
RC_GTEST_PROP(OptimizedConversion, PhasesMatchReferenceOnCreaseFans, ()) {
  RC_ASSERT(compare_conversion(*verify::fanned_box(), true) == "");
}

RC_GTEST_PROP(OptimizedConversion, ConvertMatchesReferenceOnAnyMesh, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(30), verify::any_mesh());
  RC_ASSERT(compare_convert(input) == "");
}

TEST(OptimizedConversion, RealMeshes) {
  const auto meshes = verify::real_meshes(MESH567_REAL_MESH_DIR, 20000);
  if (meshes.empty()) GTEST_SKIP() << "MESH567_REAL_MESH_DIR not set or empty";
  for (const auto& [name, soup] : meshes) {
    SCOPED_TRACE(name);
    EXPECT_EQ(compare_conversion(soup, false), "");
  }
}

}  // namespace
}  // namespace mesh567::optimized
