// Phases 1–3 together (convert_to_567): on every input — Platonic solids, bipyramids up to apex valence
// 200, generated closed meshes of genus 0–10, the stress families and CGAL's real meshes — the result is a
// valid closed mesh with the input's Euler characteristic in which every vertex has valence 5, 6 or 7,
// no vertex leaves the input surface, and converting twice gives the same soup.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <random>
#include <filesystem>
#include <iostream>
#include <set>

#include "core/io/read_mesh.hpp"
#include "core/validate.hpp"
#include "reference/convert.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/stress_meshes.hpp"
#include "verify/support/mesh_invariants.hpp"
#include "verify/support/surface_distance.hpp"

namespace mesh567::reference {
namespace {

using verify::property_size;
using verify::valence_count_outside_567;
using verify::valence_counts;

// Components by shared vertices; with the Euler characteristic it pins down the genus.
std::size_t component_count(const TriangleSoup& soup) {
  std::vector<VertexIndex> parent(soup.positions.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<VertexIndex>(i);
  const auto root = [&](VertexIndex v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const Triangle& t : soup.triangles) {
    parent[root(t[1])] = root(t[0]);
    parent[root(t[2])] = root(t[0]);
  }
  std::set<VertexIndex> roots;
  for (const Triangle& t : soup.triangles) roots.insert(root(t[0]));
  return roots.size();
}

using Converted = verify::PhaseRun<ConversionResult>;

Converted convert(const TriangleSoup& input) {
  return verify::run_phase(input, [](Mesh& mesh) { return convert_to_567(mesh); });
}

std::string violation(const TriangleSoup& input, const Converted& c) {
  if (std::string problem = verify::validity_or_euler_violation(input, c.output); !problem.empty()) return problem;
  if (component_count(c.output) != component_count(input)) return "component count changed";
  const std::size_t outside = valence_count_outside_567(c.output);
  if (outside != 0) return std::to_string(outside) + " vertices outside valence 5-7";
  if (c.result.high_valence.faces_after != c.output.triangles.size()) return "face count not reported";
  return {};
}

TEST(Conversion, FixedMeshes) {
  for (const auto& [name, soup] : verify::stress_meshes()) {
    SCOPED_TRACE(name);
    const Converted c = convert(soup);
    EXPECT_EQ(violation(soup, c), "");
  }
}

RC_GTEST_PROP(Conversion, FiveSixSevenOnClosedMeshesOfAnyGenus, ()) {
  const TriangleSoup input = *rc::gen::resize(property_size(30), verify::closed_mesh());
  RC_ASSERT(violation(input, convert(input)) == "");
}

RC_GTEST_PROP(Conversion, FiveSixSevenOnStressMeshes, ()) {
  const TriangleSoup input = *rc::gen::resize(property_size(30), verify::stress_mesh());
  RC_ASSERT(violation(input, convert(input)) == "");
}

// Zero error for phases 1-2 and the lift of §3.4 for phase 3: no vertex leaves the input surface, which is
// what lets decimation and enhancement keep every vertex on it.
RC_GTEST_PROP(Conversion, EveryVertexStaysOnTheInputSurface, ()) {
  const TriangleSoup input = *rc::gen::resize(property_size(20), verify::any_mesh());
  const Converted c = convert(input);
  RC_TAG(c.result.high_valence.pivots.empty() ? "no pivot" : "pivots");
  RC_ASSERT(verify::positions_off_surface(c.output, input).empty());
}

RC_GTEST_PROP(Conversion, Deterministic, ()) {
  const TriangleSoup input = *rc::gen::resize(property_size(20), verify::any_mesh());
  RC_ASSERT(convert(input).output == convert(input).output);
}

// Face order and each face's first corner are the only things OpenMesh numbers differently here; the
// output must not notice (ALGORITHM.md §0.1).
RC_GTEST_PROP(Conversion, IndependentOfFaceOrderAndFirstCorner, ()) {
  const TriangleSoup input = *rc::gen::resize(property_size(20), verify::any_mesh());
  TriangleSoup permuted = input;
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  std::mt19937_64 rng(seed);
  for (std::size_t i = permuted.triangles.size(); i > 1; --i) {
    std::swap(permuted.triangles[i - 1], permuted.triangles[static_cast<std::size_t>(rng() % i)]);
  }
  for (Triangle& t : permuted.triangles) {
    std::rotate(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(rng() % 3), t.end());
  }
  RC_ASSERT(convert(permuted).output == convert(input).output);
}

TEST(Conversion, RealMeshes) {
  const std::filesystem::path dir = MESH567_REAL_MESH_DIR;
  if (dir.empty() || !std::filesystem::is_directory(dir)) GTEST_SKIP() << "MESH567_REAL_MESH_DIR not set";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".off") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    TriangleSoup input;
    try {
      input = read_mesh(file).soup;
    } catch (const std::exception& e) {
      std::cout << file.filename().string() << ": not readable (" << e.what() << "), skipped\n";
      continue;
    }
    drop_unreferenced_vertices(input);
    const ValidationReport report = validate(input);
    if (!report.valid) {
      std::cout << file.filename().string() << ": not a closed manifold (" << report.problems.front()
                << "), skipped\n";
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    const Converted c = convert(input);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto in = valence_counts(input);
    const auto out = valence_counts(c.output);
    std::cout << file.filename().string() << ": F " << input.triangles.size() << " -> "
              << c.result.low_valence.faces_after << " (low: " << c.result.low_valence.valence3_replaced << " v3, "
              << c.result.low_valence.valence4_replaced << " v4) -> " << c.result.subdivide.faces_after
              << (c.result.subdivide.ran ? "" : " (1-to-9 skipped)") << " -> " << c.result.high_valence.faces_after
              << " (" << c.result.high_valence.pivots.size() << " pivots); input V3/V4/V>7 " << in[3] << "/" << in[4]
              << "/" << in[8] << "; output V5/V6/V7 " << out[5] << "/" << out[6] << "/" << out[7] << ", outside "
              << c.output.positions.size() - out[5] - out[6] - out[7] << "; " << seconds << " s\n";
    EXPECT_EQ(violation(input, c), "");
  }
}

}  // namespace
}  // namespace mesh567::reference
