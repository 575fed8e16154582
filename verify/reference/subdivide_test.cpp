// 1-to-9 subdivision (ALGORITHM.md §2): 9F faces and V + 2E + F vertices, original vertices keep index,
// position and valence, every new vertex has valence 6, every original vertex's ring is its own (valence-6
// vertices adjacent to no other original vertex), new points at exactly the stated positions and in the
// stated order, topology and validity kept, skipped exactly when no vertex has valence above 7.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <set>

#include "core/validate.hpp"
#include "reference/subdivide.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/mesh_invariants.hpp"

namespace mesh567::reference {
namespace {

using verify::euler_characteristic;
using verify::one_rings;
using verify::property_size;

using Edge = std::pair<VertexIndex, VertexIndex>;

std::vector<Edge> sorted_edges(const TriangleSoup& soup) {
  std::set<Edge> edges;
  for (const Triangle& t : soup.triangles) {
    for (std::size_t k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  }
  return {edges.begin(), edges.end()};
}

// Checks the whole contract of a forced subdivision of `input` that produced `output`.
std::string violation(const TriangleSoup& input, const TriangleSoup& output) {
  const ValidationReport report = validate(output);
  if (!report.valid) return "invalid output: " + (report.problems.empty() ? "" : report.problems.front());
  const std::size_t v = input.positions.size();
  const std::vector<Edge> edges = sorted_edges(input);
  const std::size_t e = edges.size(), f = input.triangles.size();
  if (output.triangles.size() != 9 * f) return "not 9F faces";
  if (output.positions.size() != v + 2 * e + f) return "not V + 2E + F vertices";
  if (euler_characteristic(output) != euler_characteristic(input)) return "Euler characteristic changed";
  // Positions in the stated order: edge points by ascending (min, max), the one near min first, then
  // face centres by ascending rotated triple.
  const auto third = [](const Vec3& near, const Vec3& far) {
    return Vec3{(2.0 * near.x + far.x) / 3.0, (2.0 * near.y + far.y) / 3.0, (2.0 * near.z + far.z) / 3.0};
  };
  std::vector<Vec3> expected(input.positions);
  for (const auto& [a, b] : edges) {
    expected.push_back(third(input.positions[a], input.positions[b]));
    expected.push_back(third(input.positions[b], input.positions[a]));
  }
  std::vector<Triangle> faces = input.triangles;
  for (Triangle& t : faces) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(faces.begin(), faces.end());
  for (const Triangle& t : faces) {
    const Vec3 &a = input.positions[t[0]], &b = input.positions[t[1]], &c = input.positions[t[2]];
    expected.push_back({(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0, (a.z + b.z + c.z) / 3.0});
  }
  if (expected != output.positions) return "positions differ from the stated formulas or order";
  const auto before = one_rings(input);
  const auto after = one_rings(output);
  std::vector<int> owners(output.positions.size(), 0);
  for (std::size_t i = 0; i < v; ++i) {
    if (after[i].size() != before[i].size()) return "original vertex " + std::to_string(i) + " changed valence";
    for (VertexIndex w : after[i]) {
      if (w < v) return "two original vertices are still adjacent";
      ++owners[w];
    }
  }
  for (std::size_t i = v; i < after.size(); ++i) {
    if (after[i].size() != 6) return "new vertex " + std::to_string(i) + " has valence " + std::to_string(after[i].size());
    if (owners[i] > 1) return "new vertex " + std::to_string(i) + " is in two original rings";
  }
  return {};
}

TriangleSoup subdivided(const TriangleSoup& input, SubdivideResult* result = nullptr) {
  const auto run = verify::run_phase(input, [](Mesh& mesh) { return subdivide_1_to_9(mesh, {.force = true}); });
  if (result != nullptr) *result = run.result;
  return run.output;
}

TEST(Subdivide, FixedMeshes) {
  for (const TriangleSoup& soup : {verify::tetrahedron(), verify::octahedron(), verify::icosahedron(),
                                   verify::bipyramid(12), verify::torus(5, 4), verify::pretzel(3, 1)}) {
    SubdivideResult r;
    const TriangleSoup out = subdivided(soup, &r);
    EXPECT_EQ(violation(soup, out), "");
    EXPECT_TRUE(r.ran);
    EXPECT_EQ(r.faces_after, out.triangles.size());
    EXPECT_EQ(r.vertices_added, out.positions.size() - soup.positions.size());
  }
}

TEST(Subdivide, SkippedExactlyWhenNoVertexExceedsValenceSeven) {
  //  bipyramid(7): apices of valence 7, ring of valence 4 -> nothing above 7, skipped;
  //  bipyramid(8): apices of valence 8 -> runs.
  for (int apex = 3; apex <= 10; ++apex) {
    Mesh mesh = to_openmesh(verify::bipyramid(apex));
    const TriangleSoup before = to_soup(mesh);
    const SubdivideResult r = subdivide_1_to_9(mesh);
    EXPECT_EQ(r.ran, apex > 7) << apex;
    if (!r.ran) {
      EXPECT_EQ(to_soup(mesh), before);
      EXPECT_EQ(r.faces_after, before.triangles.size());
      EXPECT_EQ(r.vertices_added, 0u);
    }
  }
}

RC_GTEST_PROP(Subdivide, NineToOneWithPrivateValenceSixRings, ()) {
  const TriangleSoup input = *rc::gen::resize(property_size(40), verify::any_mesh());
  RC_ASSERT(violation(input, subdivided(input)) == "");
}

RC_GTEST_PROP(Subdivide, Deterministic, ()) {
  const TriangleSoup input = *rc::gen::resize(property_size(30), verify::any_mesh());
  RC_ASSERT(subdivided(input) == subdivided(input));
}

}  // namespace
}  // namespace mesh567::reference
