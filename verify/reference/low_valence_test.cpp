// Low-valence removal (ALGORITHM.md §1): afterwards no vertex has valence below 5, no vertex lost valence,
// topology and validity are kept, and the refinement has zero geometric error, proved exactly from the
// recorded provenance: original vertices do not move, every new vertex sits at the stated double formula of
// its exact barycentric coordinates, every output face lies in one input face with positive orientation,
// and per input face the output faces' rational areas sum exactly to the face's.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "reference/low_valence.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/mesh_invariants.hpp"

namespace mesh567::reference {
namespace {

using verify::property_size;

using Bary = std::array<Rational, 3>;

std::vector<int> valences(const TriangleSoup& soup) {
  std::vector<int> v;
  for (const auto& s : verify::one_rings(soup)) v.push_back(static_cast<int>(s.size()));
  return v;
}

// Returns an empty string when `output` is a zero-error refinement of `input` according to `result`,
// otherwise the first violation found.
std::string zero_error_violation(const TriangleSoup& input, const TriangleSoup& output, const LowValenceResult& result) {
  std::ostringstream why;
  const std::size_t n = input.positions.size();
  if (result.input_vertices != n || output.positions.size() != n + result.provenance.size()) {
    return "vertex counts do not match the provenance";
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(output.positions[i] == input.positions[i])) return "original vertex " + std::to_string(i) + " moved";
  }
  // Input faces by their sorted vertex triple, kept oriented.
  std::map<std::array<VertexIndex, 3>, Triangle> faces;
  for (const Triangle& t : input.triangles) {
    auto key = t;
    std::sort(key.begin(), key.end());
    faces[key] = t;
  }
  // Every output vertex as exact weights on input vertices.
  std::vector<std::map<VertexIndex, Rational>> support(output.positions.size());
  for (std::size_t i = 0; i < n; ++i) support[i][static_cast<VertexIndex>(i)] = Rational(1);
  for (std::size_t i = 0; i < result.provenance.size(); ++i) {
    const Provenance& p = result.provenance[i];
    if (!faces.count(p.host)) return "new vertex " + std::to_string(n + i) + " has a host that is not an input face";
    Rational sum;
    for (std::size_t k = 0; k < 3; ++k) {
      if (p.bary[k].sign() < 0) return "negative barycentric coordinate";
      if (p.bary[k].sign() > 0) support[n + i][p.host[k]] = p.bary[k];
      sum += p.bary[k];
    }
    if (sum != Rational(1)) return "barycentric coordinates do not sum to 1";
    const Vec3 &a = input.positions[p.host[0]], &b = input.positions[p.host[1]], &c = input.positions[p.host[2]];
    const double wa = p.bary[0].to_double(), wb = p.bary[1].to_double(), wc = p.bary[2].to_double();
    const Vec3 expected{wa * a.x + wb * b.x + wc * c.x, wa * a.y + wb * b.y + wc * c.y, wa * a.z + wb * b.z + wc * c.z};
    if (!(output.positions[n + i] == expected)) return "new vertex " + std::to_string(n + i) + " is off its formula";
  }
  std::map<std::array<VertexIndex, 3>, Rational> area;
  for (const Triangle& t : output.triangles) {
    std::set<VertexIndex> used;
    for (VertexIndex v : t) {
      for (const auto& [u, w] : support[v]) used.insert(u);
    }
    if (used.size() != 3) return "an output face does not span exactly one input face";
    const std::array<VertexIndex, 3> key{*used.begin(), *std::next(used.begin()), *used.rbegin()};
    const auto host = faces.find(key);
    if (host == faces.end()) return "an output face lies in no single input face";
    std::array<Bary, 3> b;
    for (std::size_t k = 0; k < 3; ++k) {
      for (std::size_t c = 0; c < 3; ++c) {
        const auto w = support[t[k]].find(host->second[c]);
        b[k][c] = w == support[t[k]].end() ? Rational(0) : w->second;
      }
    }
    const Rational twice_area = (b[1][1] - b[0][1]) * (b[2][2] - b[0][2]) - (b[1][2] - b[0][2]) * (b[2][1] - b[0][1]);
    if (twice_area.sign() <= 0) return "an output face is degenerate or inverted in its host face";
    area[key] += twice_area;
  }
  for (const auto& [key, face] : faces) {
    const auto it = area.find(key);
    if (it == area.end() || it->second != Rational(1)) {
      why << "input face " << key[0] << "," << key[1] << "," << key[2] << " is covered with area "
          << (it == area.end() ? Rational(0) : it->second) << " instead of 1";
      return why.str();
    }
  }
  return {};
}

using Phase1 = verify::PhaseRun<LowValenceResult>;

Phase1 run(const TriangleSoup& input) {
  return verify::run_phase(input, [](Mesh& mesh) { return remove_low_valence(mesh); });
}

// Everything the phase promises, as one predicate for the fixed cases and the properties alike.
std::string violation(const TriangleSoup& input, const Phase1& r) {
  if (std::string problem = verify::validity_or_euler_violation(input, r.output); !problem.empty()) return problem;
  const std::vector<int> before = valences(input);
  const std::vector<int> after = valences(r.output);
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (after[i] < 5) return "vertex " + std::to_string(i) + " has valence " + std::to_string(after[i]);
    if (i < before.size() && after[i] < before[i]) return "vertex " + std::to_string(i) + " lost valence";
  }
  if (r.result.provenance.size() != 11 * r.result.valence3_replaced + 13 * r.result.valence4_replaced) {
    return "new vertex count is not 11 per valence-3 and 13 per valence-4 replacement";
  }
  if (r.result.faces_after != r.output.triangles.size()) return "faces_after is wrong";
  return zero_error_violation(input, r.output, r.result);
}

TEST(LowValence, FixedMeshes) {
  const std::vector<std::pair<std::string, TriangleSoup>> cases{
      {"tetrahedron", verify::tetrahedron()}, {"octahedron", verify::octahedron()},
      {"icosahedron", verify::icosahedron()}, {"bipyramid 3", verify::bipyramid(3)},
      {"bipyramid 4", verify::bipyramid(4)},  {"bipyramid 200", verify::bipyramid(200)},
      {"pretzel 2", verify::pretzel(2, 1)}};
  for (const auto& [name, soup] : cases) {
    SCOPED_TRACE(name);
    const Phase1 r = run(soup);
    EXPECT_EQ(violation(soup, r), "");
  }
}

TEST(LowValence, TetrahedronReplacesEveryStarItMeets) {
  //   3        all four vertices have valence 3: vertex 0 is replaced first (v3 pattern), which
  //  /|\       raises 1, 2, 3 to valence 4. Vertex 1's link is then two valence-7 new vertices and
  // 0-+-2      2 and 3; its v4 pattern spares one of the 7s and raises 2 and 3 to valence 5, so they
  //  \|/       are skipped at their visit (ALGORITHM.md §1.2, §1.3).
  //   1
  const Phase1 r = run(verify::tetrahedron());
  EXPECT_EQ(r.result.valence3_replaced, 1u);
  EXPECT_EQ(r.result.valence4_replaced, 1u);
  EXPECT_EQ(violation(verify::tetrahedron(), r), "");
}

TEST(LowValence, OctahedronNeedsNoSplitAfterwards) {
  // ALGORITHM.md §1.3: the valence-4 rotation spares the largest-valence link vertex, so when vertex w
  // (valence 4) is processed after its neighbour v, v's pattern centre (valence 7) is not raised to 8.
  const Phase1 r = run(verify::octahedron());
  const std::vector<int> after = valences(r.output);
  EXPECT_EQ(*std::max_element(after.begin(), after.end()), 7);
  EXPECT_EQ(r.result.valence4_replaced, 2u);
}

TEST(LowValence, MeshWithoutLowValenceIsUntouched) {
  const TriangleSoup ico = verify::icosahedron();
  const Phase1 r = run(ico);
  EXPECT_TRUE(r.result.provenance.empty());
  Mesh mesh = to_openmesh(ico);
  EXPECT_EQ(r.output, to_soup(mesh));
}

TEST(LowValence, ZeroErrorCheckRejectsAnyDeparture) {
  const TriangleSoup input = verify::octahedron();
  const Phase1 good = run(input);
  ASSERT_EQ(zero_error_violation(input, good.output, good.result), "");
  Phase1 moved = good;
  moved.output.positions.back().x = std::nextafter(moved.output.positions.back().x, 10.0);
  EXPECT_NE(zero_error_violation(input, moved.output, moved.result), "");
  Phase1 misplaced = good;
  std::swap(misplaced.result.provenance.back().bary[0], misplaced.result.provenance.back().bary[1]);
  EXPECT_NE(zero_error_violation(input, misplaced.output, misplaced.result), "");
  Phase1 folded = good;
  std::swap(folded.output.triangles.back()[1], folded.output.triangles.back()[2]);
  EXPECT_NE(zero_error_violation(input, folded.output, folded.result), "");
}

RC_GTEST_PROP(LowValence, ZeroErrorAndNoLowValenceOnClosedMeshes, ()) {
  const TriangleSoup input = *rc::gen::resize(property_size(60), verify::closed_mesh());
  const Phase1 r = run(input);
  RC_TAG(r.result.valence3_replaced > 0, r.result.valence4_replaced > 0);
  RC_ASSERT(violation(input, r) == "");
}

RC_GTEST_PROP(LowValence, ZeroErrorAndNoLowValenceOnStressMeshes, ()) {
  const TriangleSoup input = *rc::gen::resize(property_size(60), verify::stress_mesh());
  const Phase1 r = run(input);
  RC_TAG(r.result.valence3_replaced > 0, r.result.valence4_replaced > 0);
  RC_ASSERT(violation(input, r) == "");
}

RC_GTEST_PROP(LowValence, Deterministic, ()) {
  const TriangleSoup input = *rc::gen::resize(property_size(30), verify::any_mesh());
  RC_ASSERT(run(input).output == run(input).output);
}

}  // namespace
}  // namespace mesh567::reference
