// repair_degenerate_faces (ALGORITHM.md, appendix R) on generated closed meshes of genus 0..10 with
// degeneracies injected by moving vertices, which keeps the connectivity and so the genus: a vertex moved
// onto the segment between two of its neighbours (a cap), two adjacent vertices made coincident, a vertex
// moved a rounding apart from a neighbour (a needle), and clusters of these in one vertex's star. The
// repaired mesh must be valid, of the same genus, have no face below the input gate, and have every
// vertex at a position some input vertex had; a mesh without degeneracies must come back untouched.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "core/input/input_gate.hpp"
#include "core/input/repair_degenerate.hpp"
#include "core/input_error.hpp"
#include "core/mesh_stats.hpp"
#include "core/validate.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::verify {
namespace {

//! Each vertex's neighbours, sorted.
std::vector<std::vector<VertexIndex>> neighbours(const TriangleSoup& soup) {
  std::vector<std::vector<VertexIndex>> out(soup.positions.size());
  for (const Triangle& t : soup.triangles) {
    for (std::size_t c = 0; c < 3; ++c) {
      out[t[c]].push_back(t[(c + 1) % 3]);
      out[t[c]].push_back(t[(c + 2) % 3]);
    }
  }
  for (auto& ring : out) {
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  }
  return out;
}

enum class Injection { cap, coincident, needle };

//! Moves one vertex next to `v` (or `v` itself, for a cap) so that a face of v's star becomes degenerate.
void inject(TriangleSoup& soup, VertexIndex v, Injection kind, double scale) {
  const std::vector<VertexIndex> ring = neighbours(soup)[v];
  const VertexIndex u = *rc::gen::elementOf(ring);
  switch (kind) {
    case Injection::cap: {
      // v onto the segment between two neighbours that share a face with it.
      std::vector<VertexIndex> across;
      for (const Triangle& t : soup.triangles) {
        if (std::find(t.begin(), t.end(), v) == t.end()) continue;
        for (const VertexIndex w : t) {
          if (w != v && w != u && std::find(t.begin(), t.end(), u) != t.end()) across.push_back(w);
        }
      }
      const VertexIndex w = *rc::gen::elementOf(across);
      const double share = *rc::gen::element(0.25, 0.5, 0.75);
      soup.positions[v] = soup.positions[u] + share * (soup.positions[w] - soup.positions[u]);
      break;
    }
    case Injection::coincident:
      soup.positions[u] = soup.positions[v];
      break;
    case Injection::needle:
      soup.positions[u] = soup.positions[v] + Vec3{1e-13 * scale, -2e-13 * scale, 0.5e-13 * scale};
      break;
  }
}

double coordinate_scale(const TriangleSoup& soup) {
  double scale = 0.0;
  for (const Vec3& p : soup.positions) scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return scale;
}

struct Injected {
  TriangleSoup soup;
  std::size_t degenerate = 0;  //!< faces below the gate after the injections
};

//! A closed mesh of genus 0..10 with 1..6 injections, in one star or spread over the mesh.
rc::Gen<Injected> degenerate_mesh() {
  return rc::gen::exec([] {
    Injected out;
    out.soup = *closed_mesh();
    const double scale = coordinate_scale(out.soup);
    const bool one_star = *rc::gen::arbitrary<bool>();
    const auto count = *rc::gen::inRange(1, 7);
    const auto centre = *rc::gen::inRange<VertexIndex>(0, static_cast<VertexIndex>(out.soup.positions.size()));
    for (int i = 0; i < count; ++i) {
      const VertexIndex v =
          one_star ? centre : *rc::gen::inRange<VertexIndex>(0, static_cast<VertexIndex>(out.soup.positions.size()));
      inject(out.soup, v, *rc::gen::element(Injection::cap, Injection::coincident, Injection::needle), scale);
    }
    const InputGate gate(out.soup);
    for (const Triangle& t : out.soup.triangles) {
      if (gate.rejects(out.soup.positions[t[0]], out.soup.positions[t[1]], out.soup.positions[t[2]])) ++out.degenerate;
    }
    return out;
  });
}

std::vector<long> sorted_genera(const TriangleSoup& soup) {
  std::vector<long> genera = compute_stats(soup).genus_per_component;
  std::sort(genera.begin(), genera.end());
  return genera;
}

RC_GTEST_PROP(RepairDegenerate, LeavesAValidMeshOfTheSameGenusOnInputPositions, ()) {
  const Injected injected = *degenerate_mesh();
  RC_PRE(injected.degenerate > 0);
  const TriangleSoup& input = injected.soup;
  // The injections move vertices only: the mesh is still a closed manifold, now with flat faces.
  const ValidationReport before = validate_input(input);
  RC_ASSERT(!before.valid);
  for (const Problem& problem : before.details) RC_ASSERT(repairable(problem.kind));

  TriangleSoup repaired = input;
  RepairReport report;
  try {
    report = repair_degenerate_faces(repaired, "generated");
  } catch (const InputError& error) {
    // Clusters can make a collapse break the link condition; then the error names the face and why.
    const std::string message = error.what();
    RC_TAG("refused");
    RC_ASSERT(message.rfind("generated: face ", 0) == 0);
    RC_ASSERT(message.find("cannot be repaired") != std::string::npos);
    RC_ASSERT(message.find("topology") != std::string::npos || message.find("blocked") != std::string::npos ||
              message.find("makes no face thicker") != std::string::npos);
    return;
  }
  RC_TAG("repaired");
  const ValidationReport after = validate_input(repaired);
  RC_ASSERT(after.valid);
  RC_ASSERT(sorted_genera(repaired) == sorted_genera(input));
  const InputGate gate(input);
  for (const Triangle& t : repaired.triangles) {
    RC_ASSERT(!gate.rejects(repaired.positions[t[0]], repaired.positions[t[1]], repaired.positions[t[2]]));
  }
  const auto key = [](const Vec3& p) { return std::tuple(p.x, p.y, p.z); };
  std::set<std::tuple<double, double, double>> input_positions;
  for (const Vec3& p : input.positions) input_positions.insert(key(p));
  for (const Vec3& p : repaired.positions) RC_ASSERT(input_positions.count(key(p)) == 1u);
  RC_ASSERT(report.collapses + report.flips > 0);
  RC_ASSERT(report.faces_before == input.triangles.size());
  RC_ASSERT(report.faces_after == repaired.triangles.size());
  // Each collapse removes two faces, a flip none.
  RC_ASSERT(report.faces_before - report.faces_after == 2 * report.collapses);
  RC_ASSERT(repaired.positions.size() == input.positions.size() - report.collapses);
  RC_ASSERT(report.max_distance >= 0.0);
}

//! The other corner of the face on the directed edge b -> a.
VertexIndex across(const TriangleSoup& soup, VertexIndex a, VertexIndex b) {
  for (const Triangle& t : soup.triangles) {
    for (std::size_t c = 0; c < 3; ++c) {
      if (t[c] == b && t[(c + 1) % 3] == a) return t[(c + 2) % 3];
    }
  }
  throw std::logic_error("not closed");
}

RC_GTEST_PROP(RepairDegenerate, RepairsEveryIsolatedDegeneracyWhereTheTopologyAllowsIt, ()) {
  // One injection where its operation is legal (a collapse that keeps the link condition and leaves no
  // vertex of valence 2, a flip to a new edge between vertices of valence 4 or more): the repair must
  // succeed; the refusals the first property allows come from clusters only.
  TriangleSoup soup = *closed_mesh();
  const std::vector<std::vector<VertexIndex>> ring = neighbours(soup);
  const auto valence = [&](VertexIndex v) { return ring[v].size(); };
  const Triangle t = *rc::gen::elementOf(soup.triangles);
  const auto corner = *rc::gen::inRange<std::size_t>(0, 3);
  const VertexIndex a = t[corner], b = t[(corner + 1) % 3], c = t[(corner + 2) % 3];
  const VertexIndex d = across(soup, a, b);
  const Injection kind = *rc::gen::element(Injection::cap, Injection::coincident, Injection::needle);
  if (kind == Injection::cap) {
    // c onto the side a-b; flipping a-b makes c-d.
    RC_PRE(valence(a) > 3 && valence(b) > 3 && !std::binary_search(ring[c].begin(), ring[c].end(), d));
    soup.positions[c] = soup.positions[a] + 0.5 * (soup.positions[b] - soup.positions[a]);
  } else {
    std::vector<VertexIndex> common;
    std::set_intersection(ring[a].begin(), ring[a].end(), ring[b].begin(), ring[b].end(), std::back_inserter(common));
    RC_PRE(common.size() == 2u && valence(c) > 3 && valence(d) > 3);
    soup.positions[b] = soup.positions[a] + (kind == Injection::coincident ? Vec3{} : Vec3{1e-14, -1e-14, 2e-14});
  }
  const InputGate gate(soup);
  const bool degenerate = std::any_of(soup.triangles.begin(), soup.triangles.end(), [&](const Triangle& f) {
    return gate.rejects(soup.positions[f[0]], soup.positions[f[1]], soup.positions[f[2]]);
  });
  RC_ASSERT(degenerate);
  TriangleSoup repaired = soup;
  const RepairReport report = repair_degenerate_faces(repaired, "generated");
  RC_ASSERT(validate_input(repaired).valid);
  RC_ASSERT(sorted_genera(repaired) == sorted_genera(soup));
  RC_ASSERT(report.collapses + report.flips >= 1u);
}

RC_GTEST_PROP(RepairDegenerate, LeavesMeshesWithoutDegeneraciesAsTheyAre, ()) {
  const TriangleSoup input = *any_mesh();
  TriangleSoup repaired = input;
  const RepairReport report = repair_degenerate_faces(repaired, "generated");
  RC_ASSERT(repaired == input);
  RC_ASSERT(report.collapses == 0u);
  RC_ASSERT(report.flips == 0u);
  RC_ASSERT(report.faces_before == input.triangles.size());
  RC_ASSERT(report.faces_after == input.triangles.size());
  RC_ASSERT(report.max_distance == 0.0);
}

RC_GTEST_PROP(RepairDegenerate, IsDeterministic, ()) {
  const Injected injected = *degenerate_mesh();
  TriangleSoup first = injected.soup, second = injected.soup;
  try {
    repair_degenerate_faces(first, "generated");
  } catch (const InputError&) {
    RC_ASSERT_THROWS_AS(repair_degenerate_faces(second, "generated"), InputError);
    return;
  }
  repair_degenerate_faces(second, "generated");
  RC_ASSERT(first == second);
}

TEST(RepairDegenerate, FlipsAnExactCapAway) {
  // The octahedron with vertex v moved to the midpoint of its neighbours u and w, which share an edge:
  // face (u, w, v) is flat, a cap. Flipping u-w to v-d (d the vertex across u-w, v's antipode) removes it
  // and splits face (u, d, w) in two without moving the surface.
  //   u ---- v ---- w        u ---- v ---- w
  //    `.          .'    ->    `.    |    .'      (v exactly halfway between u and w)
  //      `.      .'              `.  |  .'
  //          d                       d
  TriangleSoup soup = octahedron();
  const std::vector<std::vector<VertexIndex>> ring = neighbours(soup);
  const VertexIndex v = 0;
  VertexIndex u = ring[v][0], w = ring[v][1];
  for (const VertexIndex candidate : ring[v]) {
    if (candidate != u && std::binary_search(ring[u].begin(), ring[u].end(), candidate)) w = candidate;
  }
  soup.positions[v] = 0.5 * (soup.positions[u] + soup.positions[w]);
  ASSERT_EQ(validate_input(soup).details.size(), 1u);
  ASSERT_EQ(validate_input(soup).details.front().kind, ProblemKind::zero_area);
  TriangleSoup repaired = soup;
  const RepairReport report = repair_degenerate_faces(repaired, "cap");
  EXPECT_EQ(report.flips, 1u);
  EXPECT_EQ(report.collapses, 0u);
  EXPECT_EQ(report.faces_after, 8u);
  EXPECT_TRUE(validate_input(repaired).valid) << validate_input(repaired).problems.front();
  EXPECT_EQ(repaired.positions, soup.positions);
  EXPECT_EQ(report.max_distance, 0.0);  // v lies exactly on u-w
}

TEST(RepairDegenerate, CollapsesAZeroLengthEdgeOntoTheSmallerIndex) {
  // The octahedron with a neighbour of vertex 0 moved onto it: the edge between them has zero length and
  // its two faces zero area; the collapse keeps vertex 0 and leaves a closed mesh of five vertices.
  TriangleSoup soup = octahedron();
  const std::vector<std::vector<VertexIndex>> ring = neighbours(soup);
  const VertexIndex u = 0, v = ring[0].front();
  soup.positions[v] = soup.positions[u];
  TriangleSoup repaired = soup;
  const RepairReport report = repair_degenerate_faces(repaired, "octahedron");
  EXPECT_EQ(report.collapses, 1u);
  EXPECT_EQ(report.faces_before, 8u);
  EXPECT_EQ(report.faces_after, 6u);
  EXPECT_EQ(repaired.positions.size(), 5u);
  EXPECT_TRUE(validate_input(repaired).valid) << validate_input(repaired).problems.front();
  EXPECT_EQ(report.max_distance, 0.0);
}

TEST(RepairDegenerate, RefusesACollapseThatWouldChangeTheTopologyNamingTheFace) {
  // The tetrahedron with two vertices made coincident: collapsing their edge would leave two faces on the
  // same three vertices, so the repair must refuse, naming a face.
  TriangleSoup soup = tetrahedron();
  soup.positions[1] = soup.positions[0];
  try {
    repair_degenerate_faces(soup, "tetra.off");
    FAIL() << "a tetrahedron cannot lose an edge";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("tetra.off: face ", 0), 0u) << message;
    EXPECT_NE(message.find("is degenerate and cannot be repaired: collapsing its edge (0, 1)"), std::string::npos) << message;
    EXPECT_NE(message.find("changing the topology"), std::string::npos) << message;
  }
}

TEST(RepairDegenerate, RefusesAnOpenMesh) {
  TriangleSoup soup = octahedron();
  soup.triangles.pop_back();
  EXPECT_THROW(repair_degenerate_faces(soup, "open"), std::invalid_argument);
}

}  // namespace
}  // namespace mesh567::verify
