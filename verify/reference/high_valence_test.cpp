// High-valence removal (ALGORITHM.md §3) on subdivided meshes: each vertex of valence h > 7 becomes exactly
// floor((h − 2) / 3) − 1 new valence-7 vertices plus itself at valence 5, 6 or 7, no ring vertex gains more
// than one edge, nothing outside the pivots' stars changes, topology and validity are kept, the new
// vertices have left the pivot's position, and the result is deterministic and a 5-6-7 mesh.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "reference/high_valence.hpp"
#include "reference/low_valence.hpp"
#include "reference/subdivide.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/fanned_box.hpp"
#include "verify/support/inverted_faces.hpp"
#include "verify/support/mesh_invariants.hpp"
#include "verify/support/surface_distance.hpp"

namespace mesh567::reference {
namespace {

using verify::one_rings;
using verify::property_size;

// The state phase 3 is specified for: low valences removed, then 1-to-9 subdivided.
TriangleSoup prepared(const TriangleSoup& input) {
  Mesh mesh = to_openmesh(input);
  remove_low_valence(mesh);
  subdivide_1_to_9(mesh, {.force = true});
  return to_soup(mesh);
}

using Phase3 = verify::PhaseRun<HighValenceResult>;

Phase3 run(const TriangleSoup& input) {
  return verify::run_phase(input, [](Mesh& mesh) { return remove_high_valence(mesh); });
}

std::string violation(const TriangleSoup& input, const Phase3& r) {
  if (std::string problem = verify::validity_or_euler_violation(input, r.output); !problem.empty()) return problem;
  const auto before = one_rings(input);
  const auto after = one_rings(r.output);
  const std::size_t n = input.positions.size();
  std::set<VertexIndex> pivots;
  std::size_t added = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (before[i].size() > 7) pivots.insert(static_cast<VertexIndex>(i));
  }
  if (r.result.pivots.size() != pivots.size()) return "not every vertex above valence 7 was split";
  for (const PivotSplit& s : r.result.pivots) {
    if (!pivots.count(s.pivot) || static_cast<int>(before[s.pivot].size()) != s.input_valence) return "wrong pivot";
    const int h = s.input_valence;
    if (static_cast<int>(s.new_vertices.size()) != (h - 2) / 3 - 1) return "not floor((h-2)/3)-1 new vertices";
    TriangleSoup star{input.positions, {}, {}};
    for (const Triangle& t : input.triangles) {
      if (std::find(t.begin(), t.end(), s.pivot) != t.end()) star.triangles.push_back(t);
    }
    const double tolerance = 1e-12 * verify::bounding_box_diagonal(input);
    for (VertexIndex u : s.new_vertices) {
      if (u < n || after[u].size() != 7) return "a new vertex does not have valence 7";
      if (r.output.positions[u] == input.positions[s.pivot]) return "a new vertex was not relaxed";
      if (verify::distance_to_surface(r.output.positions[u], star) > tolerance) {
        return "new vertex " + std::to_string(u) + " is not on its pivot's star";
      }
    }
    if (after[s.pivot].size() < 5 || after[s.pivot].size() > 7) return "a pivot ends outside 5-7";
    added += s.new_vertices.size();
  }
  if (r.output.positions.size() != n + added || r.result.vertices_added != added) return "unaccounted vertices";
  for (std::size_t i = 0; i < n; ++i) {
    if (pivots.count(static_cast<VertexIndex>(i))) continue;
    if (!(r.output.positions[i] == input.positions[i])) return "vertex " + std::to_string(i) + " moved";
    if (after[i].size() > before[i].size() + 1 || after[i].size() < before[i].size()) {
      return "vertex " + std::to_string(i) + " went from valence " + std::to_string(before[i].size()) + " to " +
             std::to_string(after[i].size());
    }
  }
  // Nothing outside the pivots' stars changes: every input face without a pivot survives.
  const std::set<Triangle> out_faces(r.output.triangles.begin(), r.output.triangles.end());
  for (const Triangle& t : input.triangles) {
    const bool in_star = std::any_of(t.begin(), t.end(), [&](VertexIndex v) { return pivots.count(v) > 0; });
    if (!in_star && !out_faces.count(t)) return "a face outside every pivot's star changed";
  }
  if (r.result.faces_after != r.output.triangles.size()) return "faces_after is wrong";
  return {};
}

bool is_567(const TriangleSoup& soup) { return verify::valence_count_outside_567(soup) == 0; }

TEST(HighValence, EveryApexValenceOfASubdividedBipyramid) {
  //        apex (valence h)
  //       / | \ .. \        after 1-to-9 each apex is ringed by h valence-6 vertices of its own;
  //   ring of h vertices    the ring vertices of the bipyramid keep valence 4 → raised to 5 first.
  //       \ | / .. /
  //        apex
  for (int h = 3; h <= 40; ++h) {
    SCOPED_TRACE(h);
    const TriangleSoup input = prepared(verify::bipyramid(h));
    const Phase3 r = run(input);
    EXPECT_EQ(violation(input, r), "");
    EXPECT_TRUE(is_567(r.output));
  }
}

TEST(HighValence, ApexValence200) {
  const TriangleSoup input = prepared(verify::bipyramid(200));
  const Phase3 r = run(input);
  EXPECT_EQ(violation(input, r), "");
  EXPECT_TRUE(is_567(r.output));
  // Phase 1 raised the apices above 200 (each ring vertex's pattern gains one of them).
  ASSERT_EQ(r.result.pivots.size(), 2u);
  for (const PivotSplit& s : r.result.pivots) {
    EXPECT_GE(s.input_valence, 200);
    EXPECT_EQ(static_cast<int>(s.new_vertices.size()), (s.input_valence - 2) / 3 - 1);
  }
}

using Plane = std::map<VertexIndex, std::pair<double, double>>;

//! ALGORITHM.md §3.4's Jacobi iterations from the origin, in the given placement of the pivot and ring.
Plane relaxed(Plane plane, const PivotSplit& s, const std::vector<std::set<VertexIndex>>& n) {
  for (VertexIndex u : s.new_vertices) plane[u] = {0.0, 0.0};
  const int iterations = static_cast<int>((s.new_vertices.size() + 1) / 2);
  for (int it = 0; it < iterations; ++it) {
    Plane next;
    for (VertexIndex u : s.new_vertices) {
      double x = 50.0 * plane[u].first;
      double y = 50.0 * plane[u].second;
      for (VertexIndex q : n[u]) {  // std::set: ascending
        x += plane.at(q).first;
        y += plane.at(q).second;
      }
      const double weight = 50.0 + static_cast<double>(n[u].size());
      next[u] = {x / weight, y / weight};
    }
    for (const auto& [u, at] : next) plane[u] = at;
  }
  return plane;
}

struct Located {
  std::size_t sector = 0;
  double l1 = 0.0;
  double l2 = 0.0;
  double least = -1.0;
};

Located locate(const std::pair<double, double>& u, const Plane& plane, const std::vector<VertexIndex>& ring) {
  Located best;
  for (std::size_t j = 0; j < ring.size(); ++j) {
    const auto [ax, ay] = plane.at(ring[j]);
    const auto [bx, by] = plane.at(ring[(j + 1) % ring.size()]);
    const double d = ax * by - ay * bx;
    const double l1 = (u.first * by - u.second * bx) / d;
    const double l2 = (ax * u.second - ay * u.first) / d;
    const double least = std::min({l1, l2, (1.0 - l1) - l2});
    if (j == 0 || least > best.least) best = {j, l1, l2, least};
    if (best.least >= 0.0) break;
  }
  return best;
}

// ALGORITHM.md §3.4 recomputed from the output's topology and the input positions: the new vertices are
// relaxed from the pivot in the unfolded ring (true spoke lengths, corner angles scaled to a full turn),
// or in the regular one when the star does not unfold or a point lands outside it, and lifted onto the
// sector that holds them; the output must agree bit for bit. The bipyramid's apices are cones, so their
// stars really are unfolded.
TEST(HighValence, RelaxationFollowsTheStatedFormula) {
  for (const int apex : {8, 9, 13, 40}) {
    SCOPED_TRACE(apex);
    const TriangleSoup input = prepared(verify::bipyramid(apex));
    const Phase3 r = run(input);
    const auto n = one_rings(r.output);
    ASSERT_FALSE(r.result.pivots.empty());
    for (const PivotSplit& s : r.result.pivots) {
      // The input ring in orientation order: the face (pivot, r_j, r_{j+1}) gives r_{j+1} after r_j.
      std::map<VertexIndex, VertexIndex> after_in_ring;
      for (const Triangle& t : input.triangles) {
        for (std::size_t k = 0; k < 3; ++k) {
          if (t[k] == s.pivot) after_in_ring[t[(k + 1) % 3]] = t[(k + 2) % 3];
        }
      }
      std::vector<VertexIndex> ring{after_in_ring.begin()->first};
      while (after_in_ring.at(ring.back()) != ring.front()) ring.push_back(after_in_ring.at(ring.back()));
      const std::size_t size = ring.size();
      const Vec3 p = input.positions[s.pivot];

      std::vector<double> corner(size);
      double total = 0.0;
      for (std::size_t j = 0; j < size; ++j) {
        const Vec3 e = input.positions[ring[j]] - p;
        const Vec3 f = input.positions[ring[(j + 1) % size]] - p;
        corner[j] = std::atan2(norm(cross(e, f)), dot(e, f));
        total += corner[j];
      }
      Plane unfolded{{s.pivot, {0.0, 0.0}}};
      double turned = 0.0;
      bool unfolds = total > 0.0;
      for (std::size_t j = 0; j < size && unfolds; ++j) {
        const double radius = norm(input.positions[ring[j]] - p);
        unfolds = radius > 0.0 && 2.0 * corner[j] < total;
        const double angle = (turned * 6.283185307179586) / total;
        unfolded[ring[j]] = {radius * std::cos(angle), radius * std::sin(angle)};
        turned += corner[j];
      }
      Plane regular{{s.pivot, {0.0, 0.0}}};
      for (std::size_t j = 0; j < size; ++j) {
        const double angle = (6.283185307179586 * static_cast<double>(j)) / static_cast<double>(size);
        regular[ring[j]] = {std::cos(angle), std::sin(angle)};
      }
      ASSERT_TRUE(unfolds);
      Plane plane = relaxed(unfolded, s, n);
      const bool all_held = std::all_of(s.new_vertices.begin(), s.new_vertices.end(),
                                        [&](VertexIndex u) { return locate(plane.at(u), plane, ring).least >= 0.0; });
      if (!all_held) plane = relaxed(regular, s, n);
      for (VertexIndex u : s.new_vertices) {
        const Located at = locate(plane.at(u), plane, ring);
        const Vec3 expected = (p + at.l1 * (input.positions[ring[at.sector]] - p)) +
                              at.l2 * (input.positions[ring[(at.sector + 1) % size]] - p);
        EXPECT_EQ(r.output.positions[u], expected) << "new vertex " << u;
      }
    }
  }
}

TEST(HighValence, RelaxationRunsAtLeastHalfTheNewVertexCount) {
  // Asking for fewer iterations than ceil(k / 2) changes nothing (the minimum applies to every pivot);
  // asking for more than every pivot's minimum moves the new vertices further.
  const TriangleSoup input = prepared(verify::bipyramid(30));
  const auto with = [&](int iterations, HighValenceResult* result = nullptr) {
    Mesh mesh = to_openmesh(input);
    const HighValenceResult r = remove_high_valence(mesh, {.alpha = 50.0, .relaxation_iterations = iterations});
    if (result != nullptr) *result = r;
    return to_soup(mesh);
  };
  HighValenceResult r;
  const TriangleSoup by_default = with(0, &r);
  ASSERT_FALSE(r.pivots.empty());
  int smallest = 1 << 20;
  int largest = 0;
  for (const PivotSplit& s : r.pivots) {
    const int minimum = static_cast<int>((s.new_vertices.size() + 1) / 2);
    smallest = std::min(smallest, minimum);
    largest = std::max(largest, minimum);
  }
  ASSERT_GE(smallest, 2);
  EXPECT_EQ(with(smallest), by_default);
  EXPECT_EQ(with(smallest - 1), by_default);
  EXPECT_NE(with(largest + 1), by_default);
}

Phase3 run_at_rigidity(const TriangleSoup& input, double rigidity) {
  return verify::run_phase(input, [&](Mesh& mesh) { return remove_high_valence(mesh, {.rigidity = rigidity}); });
}

// ALGORITHM.md §3.5's candidates: (c * L) / C for c < C = min(L, 32).
bool is_candidate(const PivotSplit& s) {
  const auto size = static_cast<std::size_t>(s.input_valence);
  const std::size_t count = std::min<std::size_t>(size, 32);
  for (std::size_t c = 0; c < count; ++c) {
    if ((c * size) / count == s.arc_start) return true;
  }
  return false;
}

// A pivot inside a crease with a fan of thin triangles on one side (turbine's fans): with the arcs
// starting at the ring's smallest index, faces of the pivot's star fold over it (the premise, seen with
// the choice switched off by a rigidity no dot product is below); with the arc start of §3.5 the top fan's
// apex P moves its arc start and no inverted face is left at P or its new vertices. (The bottom fan's apex,
// whose star low-valence removal changed, keeps one fold at every candidate.)
TEST(HighValence, ArcStartUnfoldsACreaseFan) {
  const std::vector<double> xs{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  const TriangleSoup input = prepared(verify::fanned_box(xs, 0.3));
  const auto apex = static_cast<VertexIndex>(2 * xs.size() + 1);  // fanned_box's P: after the back edges and (0, 0, 1)
  ASSERT_EQ(input.positions[apex], (Vec3{0.3, 0.0, 1.0}));
  const Phase3 fixed_start = run_at_rigidity(input, -1.0);
  for (const PivotSplit& s : fixed_start.result.pivots) EXPECT_EQ(s.arc_start, 0u);
  const std::size_t folded = verify::inverted_faces_by_brute_force(fixed_start.output, input);
  EXPECT_GE(folded, 3u);

  const Phase3 r = run(input);
  EXPECT_EQ(violation(input, r), "");
  EXPECT_TRUE(is_567(r.output));
  EXPECT_LT(verify::inverted_faces_by_brute_force(r.output, input), folded);
  const auto at_apex = std::find_if(r.result.pivots.begin(), r.result.pivots.end(),
                                    [&](const PivotSplit& s) { return s.pivot == apex; });
  ASSERT_NE(at_apex, r.result.pivots.end());
  EXPECT_NE(at_apex->arc_start, 0u);
  std::set<VertexIndex> star(at_apex->new_vertices.begin(), at_apex->new_vertices.end());
  star.insert(apex);
  TriangleSoup around{r.output.positions, {}, {}};
  for (const Triangle& t : r.output.triangles) {
    if (std::any_of(t.begin(), t.end(), [&](VertexIndex v) { return star.count(v) != 0; })) around.triangles.push_back(t);
  }
  EXPECT_EQ(verify::inverted_faces_by_brute_force(around, input), 0u);
}

// The choice never leaves more inverted faces than the arcs at the smallest index would.
RC_GTEST_PROP(HighValence, ArcStartNeverAddsInvertedFaces, ()) {
  const TriangleSoup input = prepared(*verify::fanned_box());
  const Phase3 r = run(input);
  const Phase3 fixed_start = run_at_rigidity(input, -1.0);
  RC_TAG(r.output == fixed_start.output ? "every arc at the smallest index" : "an arc start moved");
  RC_ASSERT(violation(input, r) == "");
  RC_ASSERT(is_567(r.output));
  RC_ASSERT(verify::inverted_faces_by_brute_force(r.output, input) <=
            verify::inverted_faces_by_brute_force(fixed_start.output, input));
  for (const PivotSplit& s : r.result.pivots) RC_ASSERT(is_candidate(s));
}

// Only a pivot with two crease spokes chooses: a star whose sectors are all alike keeps s = 0, and so does
// every pivot when no dot product can be below the rigidity.
RC_GTEST_PROP(HighValence, ArcStartMovesOnlyAtCreases, ()) {
  const TriangleSoup input = prepared(*rc::gen::resize(property_size(25), verify::any_mesh()));
  for (const PivotSplit& s : run_at_rigidity(input, -1.0).result.pivots) RC_ASSERT(s.arc_start == 0u);
  for (const PivotSplit& s : run(input).result.pivots) RC_ASSERT(is_candidate(s));
}

RC_GTEST_PROP(HighValence, TheoremOnPreparedMeshes, ()) {
  const TriangleSoup input = prepared(*rc::gen::resize(property_size(25), verify::any_mesh()));
  const Phase3 r = run(input);
  RC_TAG(r.result.pivots.empty() ? "no pivot" : "pivots");
  RC_ASSERT(violation(input, r) == "");
  RC_ASSERT(is_567(r.output));
}

RC_GTEST_PROP(HighValence, TheoremOnStressMeshes, ()) {
  const TriangleSoup input = prepared(*rc::gen::resize(property_size(25), verify::stress_mesh()));
  const Phase3 r = run(input);
  RC_TAG(r.result.pivots.empty() ? "no pivot" : "pivots");
  RC_ASSERT(violation(input, r) == "");
  RC_ASSERT(is_567(r.output));
}

RC_GTEST_PROP(HighValence, Deterministic, ()) {
  const TriangleSoup input = prepared(*rc::gen::resize(property_size(20), verify::stress_mesh()));
  RC_ASSERT(run(input).output == run(input).output);
}

}  // namespace
}  // namespace mesh567::reference
