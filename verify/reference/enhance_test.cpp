// Geometry enhancement: flips change the connectivity and keep the vertex set and the face count;
// the length pass's collapses and splits change both, by one vertex and two faces each, within the
// face band; all keep the genus and every valence in 5..7. Fixed feature vertices (corners) stay where
// they are, crease vertices on their two input crease edges unless a length-pass collapse removed them
// (known answers on a box with unequally spaced edge vertices, properties on generated meshes and random
// boxes), and tips within their reach of their input positions unless the length pass collapsed or placed
// them (a cone's apex pulled within its reach and refused beyond it, properties on cones and generated
// meshes); the roles are found again by brute force (verify/support/brute_force_creases);
// the length pass's roles (5.5.0: which vertex a collapse may remove into which, which edges may be
// split) are checked one operation at a time, and its feature collapses shown to happen in a stated
// share of pipeline runs on sharp creases; afterwards every vertex lies on the input
// surface (checked by brute force over all input triangles), the guard keeps every face from collapsing,
// and no flip pass or iteration adds a face reversed against the input's normals. The pipeline
// properties run the whole reference pipeline (conversion, pinned decimation, enhancement); without the
// length pass they recompute every flip pass and iteration from the formulas of ALGORITHM.md 5.4-5.5,
// bit for bit (tips and their reach included), and with it they check the promises of 5.6 after every
// number of iterations. On a decimated mesh the length pass makes the edge lengths measurably more even.
// Hand-built, a fold that only a repair flip takes out, a cap that only a cap flip takes out, and a cap
// whose flip the flatness against the face that is not a cap refuses (5.5.1).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include "core/crease_vertices.hpp"
#include "core/feature_vertices.hpp"
#include "core/io/read_mesh.hpp"
#include "core/metrics/triangle_bvh.hpp"
#include "core/numeric/closest_point.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/star_landing.hpp"
#include "core/numeric/surface_normals.hpp"
#include "core/phases/input_surface.hpp"
#include "core/phases/inversion_check.hpp"
#include "core/phases/length_rules.hpp"
#include "core/phases/relaxation.hpp"
#include "core/validate.hpp"
#include "reference/convert.hpp"
#include "reference/decimate.hpp"
#include "reference/enhance.hpp"
#include "reference/length_pass.hpp"
#include "verify/support/brute_force_creases.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/cones.hpp"
#include "verify/support/folded_quad.hpp"
#include "verify/support/inverted_faces.hpp"
#include "verify/support/mesh_invariants.hpp"
#include "verify/support/sharp_box.hpp"
#include "verify/support/standing_cap.hpp"
#include "verify/support/surface_distance.hpp"
#include "verify/support/tip_reach.hpp"

namespace mesh567::reference {
namespace {

using verify::BruteForceCreases;
using verify::bounding_box_diagonal;
using verify::distance_to_surface;
using verify::target_edge_by_the_formula;
using verify::within_reach_of_tip;

double mean_edge_length(const TriangleSoup& soup) {
  double sum = 0.0;
  for (const Triangle& t : soup.triangles) {
    for (std::size_t i = 0; i < 3; ++i) sum += norm(soup.positions[t[i]] - soup.positions[t[(i + 1) % 3]]);
  }
  return sum / static_cast<double>(3 * soup.triangles.size());
}

std::vector<std::size_t> valences(const TriangleSoup& soup) {
  std::vector<std::set<VertexIndex>> ring(soup.positions.size());
  for (const Triangle& t : soup.triangles) {
    for (std::size_t k = 0; k < 3; ++k) ring[t[k]].insert({t[(k + 1) % 3], t[(k + 2) % 3]});
  }
  std::vector<std::size_t> out;
  for (const auto& r : ring) out.push_back(r.size());
  return out;
}

bool is_567(const TriangleSoup& soup) {
  const std::vector<std::size_t> d = valences(soup);
  return std::all_of(d.begin(), d.end(), [](std::size_t v) { return v >= 5 && v <= 7; });
}

using Creases = std::vector<std::optional<CreaseEnds>>;

//! The distance from p to segment [a, b], in extended precision.
long double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const std::array<long double, 3> d{static_cast<long double>(b.x) - a.x, static_cast<long double>(b.y) - a.y,
                                     static_cast<long double>(b.z) - a.z};
  const std::array<long double, 3> e{static_cast<long double>(p.x) - a.x, static_cast<long double>(p.y) - a.y,
                                     static_cast<long double>(p.z) - a.z};
  const long double length2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  long double t = length2 > 0 ? (e[0] * d[0] + e[1] * d[1] + e[2] * d[2]) / length2 : 0;
  t = std::clamp(t, 0.0L, 1.0L);
  long double sum = 0;
  for (std::size_t i = 0; i < 3; ++i) sum += (e[i] - t * d[i]) * (e[i] - t * d[i]);
  return std::sqrt(sum);
}

//! Whether p lies on the slide domain of crease vertex v of `input` (ALGORITHM.md 5.2), within `tolerance`.
bool on_slide_domain(const Vec3& p, const TriangleSoup& input, VertexIndex v, const CreaseEnds& ends, double tolerance) {
  const Vec3& c = input.positions[v];
  return distance_to_segment(p, c, input.positions[ends[0]]) <= tolerance ||
         distance_to_segment(p, c, input.positions[ends[1]]) <= tolerance;
}

//! A mesh as enhancement's promises are stated over it: the soup, whose vertex k is mesh vertex handle[k]
//! (to_soup lists the live vertices in ascending handle order), and the vertex slots, deleted ones
//! included, so that a vertex made later can be seen to be appended (ALGORITHM.md 0.1).
struct MeshState {
  TriangleSoup soup;
  std::vector<VertexIndex> handle;
  std::size_t slots = 0;
};

MeshState state_of(const Mesh& mesh) {
  MeshState state{to_soup(mesh), {}, mesh.n_vertices()};
  for (const auto v : mesh.vertices()) state.handle.push_back(static_cast<VertexIndex>(v.idx()));
  return state;
}

//! Everything enhancement promises about positions and connectivity (ALGORITHM.md 5.6), for a mesh whose
//! vertex handle i < input size was input vertex i (`classes`, the input's features, crease vertices, tips
//! and corners found by brute force, are indexed by it): the vertex
//! set changes only by the splits' appended vertices and the collapses' removed ones, each changing the
//! face count by two, so the Euler characteristic is kept and the face count stays within the band of
//! 5.5.0 around the count at the start; the face list changes only when something flipped, split or
//! collapsed; a 5-6-7 mesh stays 5-6-7; no vertex added is a feature (each is appended past the slots,
//! so it is no input vertex); every fixed vertex (corner) stays, bitwise unmoved; every crease vertex either
//! stays on its slide domain or is gone, and then it is one of the vertices removed, which the collapses
//! bound, as is every tip that is gone; when nothing collapsed (no length-pass placement can have moved a
//! tip: a split moves no vertex there was) every tip is within its reach of its input position;
//! fixed_vertices, sliding_vertices and tip_vertices count the live corners, crease vertices and tips at
//! the start; a face that
//! is degenerate afterwards was there, degenerate, before (every face a move, a flip or a length-pass
//! operation touches is tested not to be); and every other vertex lies on the input surface unless the
//! guard refused all its moves, which leaves it where it was or, after a collapse placed it at the removed
//! vertex's position, where that one was. (validate() of `after` is checked by the callers.) Returns how
//! many vertices were left off the surface; `creases_removed`, when given, gets how many crease vertices
//! are gone.
std::size_t check_enhanced(const MeshState& before, const MeshState& after, const TriangleSoup& input,
                           const BruteForceCreases& classes, const EnhanceResult& result,
                           std::size_t* creases_removed = nullptr) {
  std::map<VertexIndex, std::size_t> was;  // handle -> soup vertex before
  for (std::size_t k = 0; k < before.handle.size(); ++k) was[before.handle[k]] = k;
  const std::set<VertexIndex> is(after.handle.begin(), after.handle.end());
  std::size_t added = 0;
  for (const VertexIndex h : after.handle) {
    if (was.contains(h)) continue;
    RC_ASSERT(h >= before.slots);
    RC_ASSERT(h < before.slots + result.splits);
    // (Evaluated first: RC_ASSERT takes its expression apart, so || would not short-circuit.)
    const bool is_feature = h < classes.features.size() && classes.features[h];
    RC_ASSERT(!is_feature);
    ++added;
  }
  std::vector<Vec3> removed_at;  // where the vertices that were removed were before
  for (std::size_t k = 0; k < before.handle.size(); ++k) {
    if (!is.contains(before.handle[k])) removed_at.push_back(before.soup.positions[k]);
  }
  // A vertex made by one split and removed by a later collapse counts in both, so the vertices seen
  // added and removed are at most the splits and collapses, and differ by as much.
  RC_ASSERT(added <= result.splits);
  RC_ASSERT(removed_at.size() <= result.collapses);
  RC_ASSERT(added + result.collapses == removed_at.size() + result.splits);
  const std::size_t faces = before.soup.triangles.size();
  RC_ASSERT(after.soup.triangles.size() + 2 * removed_at.size() == faces + 2 * added);
  RC_ASSERT(after.soup.triangles.size() >= static_cast<std::size_t>(std::floor(0.99 * static_cast<double>(faces))));
  RC_ASSERT(after.soup.triangles.size() <= static_cast<std::size_t>(std::floor(1.04 * static_cast<double>(faces))));
  RC_ASSERT(verify::euler_characteristic(after.soup) == verify::euler_characteristic(before.soup));
  if (result.flips == 0 && result.collapses == 0 && result.splits == 0) {
    RC_ASSERT(after.soup.triangles == before.soup.triangles);
  }
  if (is_567(before.soup)) RC_ASSERT(is_567(after.soup));

  // Fixed vertices are never deleted; a crease vertex or a tip may be, by a collapse (so it is among
  // removed_at, which the collapses bound, above). The counts are of the features live at the start.
  std::size_t fixed_at_start = 0;
  std::size_t creases_at_start = 0;
  std::size_t tips_at_start = 0;
  std::size_t creases_gone = 0;
  for (const VertexIndex h : before.handle) {
    if (classes.crease(h)) {
      ++creases_at_start;
      if (!is.contains(h)) ++creases_gone;
    } else if (classes.tip(h)) {
      ++tips_at_start;
    } else if (classes.corner(h)) {
      ++fixed_at_start;
      RC_ASSERT(is.contains(h));
    }
  }
  RC_ASSERT(result.fixed_vertices == fixed_at_start);
  RC_ASSERT(result.sliding_vertices == creases_at_start);
  RC_ASSERT(result.tip_vertices == tips_at_start);
  RC_ASSERT(creases_gone <= result.collapses);
  if (creases_removed != nullptr) *creases_removed = creases_gone;
  // Soup vertex order follows the handles, so a face's smallest soup index is its smallest handle and
  // a face in handles keeps its canonical rotation.
  const auto in_handles = [](const MeshState& state, const Triangle& t) {
    return Triangle{state.handle[t[0]], state.handle[t[1]], state.handle[t[2]]};
  };
  std::map<Triangle, bool> degenerate_before;
  for (const Triangle& t : before.soup.triangles) {
    const std::vector<Vec3>& p = before.soup.positions;
    degenerate_before[in_handles(before, t)] = numeric::is_degenerate(p[t[0]], p[t[1]], p[t[2]]);
  }
  for (const Triangle& t : after.soup.triangles) {
    const std::vector<Vec3>& p = after.soup.positions;
    if (!numeric::is_degenerate(p[t[0]], p[t[1]], p[t[2]])) continue;
    const auto it = degenerate_before.find(in_handles(after, t));
    RC_ASSERT(it != degenerate_before.end());
    RC_ASSERT(it->second);
  }

  const double tolerance = 1e-9 * bounding_box_diagonal(input);
  std::size_t off_surface = 0;
  for (std::size_t k = 0; k < after.soup.positions.size(); ++k) {
    const VertexIndex h = after.handle[k];
    const Vec3& p = after.soup.positions[k];
    if (classes.crease(h)) {
      const std::set<VertexIndex>& ends = classes.crease_neighbours[h];
      RC_ASSERT(on_slide_domain(p, input, h, CreaseEnds{*ends.begin(), *ends.rbegin()}, tolerance));
    } else if (classes.corner(h)) {
      RC_ASSERT(p == input.positions[h]);
    } else if (classes.tip(h) && result.collapses == 0) {
      RC_ASSERT(within_reach_of_tip(p, input, h, faces));
    }
    if (verify::within_distance_of_surface(p, input, tolerance)) continue;
    RC_ASSERT(result.rejected_moves >= result.iterations);
    RC_ASSERT(was.contains(h));
    RC_ASSERT(p == before.soup.positions[was.at(h)] ||
              std::find(removed_at.begin(), removed_at.end(), p) != removed_at.end());
    ++off_surface;
  }
  return off_surface;
}

TEST(FeatureVertices, TetrahedronCornersAreFeaturesBelowOneThirdOnly) {
  // Any two faces of the regular tetrahedron have unit normals with dot product exactly -1/3.
  const TriangleSoup tetrahedron = verify::tetrahedron();
  EXPECT_EQ(feature_vertices(tetrahedron, 0.15), std::vector<bool>(4, true));
  EXPECT_EQ(feature_vertices(tetrahedron, -0.33), std::vector<bool>(4, true));
  EXPECT_EQ(feature_vertices(tetrahedron, -0.34), std::vector<bool>(4, false));
}

TEST(FeatureVertices, SmoothSurfaceHasNone) {
  const std::vector<bool> feature = feature_vertices(verify::ellipsoid(12), 0.15);
  EXPECT_EQ(std::count(feature.begin(), feature.end(), true), 0);
}

RC_GTEST_PROP(Enhance, JitteredMeshReturnsOntoTheSurface, ()) {
  const TriangleSoup input = *verify::closed_mesh();
  const double rigidity = *rc::gen::element(0.15, 0.5, 0.9);
  const std::vector<bool> feature = feature_vertices(input, rigidity);
  Mesh mesh = to_openmesh(input);
  // Move every non-feature vertex off the surface by up to a fifth of the mean edge length.
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  std::uniform_real_distribution<double> offset(-0.2 * mean_edge_length(input), 0.2 * mean_edge_length(input));
  for (const auto v : mesh.vertices()) {
    if (feature[static_cast<std::size_t>(v.idx())]) continue;
    // Braces: their three draws happen in order, whichever compiler (a call's arguments have no order).
    mesh.set_point(v, mesh.point(v) + Mesh::Point{offset(rng), offset(rng), offset(rng)});
  }
  const MeshState before = state_of(mesh);
  EnhanceOptions options;
  options.iterations = *rc::gen::inRange(1, 12);
  const EnhanceResult result = enhance(mesh, InputSurface(input, rigidity), options);
  RC_ASSERT(result.iterations == static_cast<std::size_t>(options.iterations));
  // Every input vertex is live at the start, so every feature is counted as one of the three kinds.
  const BruteForceCreases classes = verify::brute_force_creases(input, rigidity);
  const std::vector<bool> tips = classes.tips();
  RC_ASSERT(result.fixed_vertices + result.sliding_vertices + result.tip_vertices ==
            static_cast<std::size_t>(std::count(feature.begin(), feature.end(), true)));
  RC_ASSERT(result.tip_vertices == static_cast<std::size_t>(std::count(tips.begin(), tips.end(), true)));
  const MeshState after = state_of(mesh);
  if (validate(before.soup).valid) RC_ASSERT(validate(after.soup).valid);
  const std::size_t off_surface = check_enhanced(before, after, input, classes, result);
  RC_CLASSIFY(off_surface > 0, "guard kept a vertex off the surface");
  RC_CLASSIFY(result.tip_vertices > 0, "has tips");
  RC_CLASSIFY(result.collapses > 0, "collapsed a short edge");
  RC_CLASSIFY(result.splits > 0, "split a long edge");
}

//! ALGORITHM.md 5.4-5.5 recomputed on the soup, with neither OpenMesh nor the search grid nor the core
//! helpers: brute-force nearest input triangle, stars, rings and normals rebuilt from the face lists.
//! `fixed`, `crease` (its input crease ends) and `tip` are per soup vertex and, in this test, soup vertex k
//! is input vertex input_index[k] (when it is a feature). A tip is relaxed and projected as a vertex that
//! is no feature, its correspondence the nearest corner as theirs, and a candidate of it is safe only
//! within 0.25 L of its input position, L the target edge of 5.5.0 over the mesh's faces (with no length
//! pass here).
//! `reversed` and `inverted` hold the numbers of reversed and of inverted faces (5.4) before the first
//! iteration and after each flip pass and each iteration.
struct Recomputed {
  std::vector<Vec3> positions;
  std::vector<Triangle> triangles;  // canonical, sorted
  std::vector<std::vector<Triangle>> moved_on;  // the faces while each iteration's moves were accepted
  std::size_t rejected_moves = 0;
  std::size_t flips = 0;
  std::size_t regularity_only_flips = 0;  // flips that rule 6 allows by the valences only
  std::size_t repair_flips = 0;           // flips that took an inverted face out (5.5.1)
  std::size_t cap_flips = 0;              // flips judged flat against the face that is not a cap (5.5.1)
  std::vector<std::size_t> reversed;
  std::vector<std::size_t> inverted;
  std::size_t refused_as_inverted = 0;  // candidates and flips that only the inverted-face test refused
};

//! ALGORITHM.md 0.3's largest cosine, written out again.
double largest_cosine_by_the_formula(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  if (numeric::is_degenerate(p0, p1, p2)) return 1.0;
  const std::array<Vec3, 3> p{p0, p1, p2};
  double largest = -2.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3 u = p[(i + 1) % 3] - p[i];
    const Vec3 v = p[(i + 2) % 3] - p[i];
    largest = std::max(largest, dot(u, v) / std::sqrt(dot(u, u) * dot(v, v)));
  }
  return largest;
}

Recomputed enhance_by_the_formulas(const TriangleSoup& mesh, const std::vector<bool>& fixed, const Creases& crease,
                                   const std::vector<bool>& tip, const TriangleSoup& input,
                                   const std::vector<VertexIndex>& input_index, const EnhanceOptions& options) {
  const auto canonical = [](Triangle t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  const auto sorted = [](Triangle t) {
    std::sort(t.begin(), t.end());
    return t;
  };
  const std::vector<Vec3>& in = input.positions;
  std::vector<Triangle> input_faces;
  for (const Triangle& t : input.triangles) input_faces.push_back(canonical(t));
  std::sort(input_faces.begin(), input_faces.end(),
            [&](const Triangle& l, const Triangle& r) { return sorted(l) < sorted(r); });
  std::vector<std::vector<Triangle>> star(in.size());
  for (const Triangle& t : input_faces) {
    for (std::size_t k = 0; k < 3; ++k) {
      star[t[k]].push_back(t);
    }
  }
  std::vector<Vec3> normal(in.size());
  for (std::size_t j = 0; j < in.size(); ++j) {
    Vec3 sum{};
    for (const Triangle& t : star[j]) sum = sum + cross(in[t[1]] - in[t[0]], in[t[2]] - in[t[0]]);
    if (norm(sum) > 0.0) normal[j] = sum / norm(sum);
  }
  const std::size_t n = mesh.positions.size();
  // The connectivity as directed edges: (a, b) -> c for every face (a, b, c), in orientation order.
  std::map<std::pair<VertexIndex, VertexIndex>, VertexIndex> third;
  for (const Triangle& t : mesh.triangles) {
    for (std::size_t k = 0; k < 3; ++k) third[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
  }
  std::vector<std::set<VertexIndex>> ring(n);
  std::vector<std::vector<Triangle>> faces_around(n);
  std::vector<Triangle> triangles;
  const auto rebuild = [&] {
    triangles.clear();
    for (const auto& [edge, c] : third) {
      if (edge.first < edge.second && edge.first < c) triangles.push_back({edge.first, edge.second, c});
    }
    std::sort(triangles.begin(), triangles.end());
    for (std::size_t v = 0; v < n; ++v) {
      ring[v].clear();
      faces_around[v].clear();
    }
    for (const Triangle& t : triangles) {
      for (std::size_t k = 0; k < 3; ++k) {
        ring[t[k]].insert({t[(k + 1) % 3], t[(k + 2) % 3]});
        faces_around[t[k]].push_back(t);
      }
    }
  };
  rebuild();
  struct Landing {
    Vec3 point;
    double d2 = std::numeric_limits<double>::infinity();
    VertexIndex corner = 0;
  };
  const auto land = [&](const Vec3& q, VertexIndex c) {
    Landing best;
    Triangle landed{};
    for (const Triangle& t : star[c]) {
      const Vec3 x = numeric::closest_point_on_triangle(q, in[t[0]], in[t[1]], in[t[2]]);
      if (squared_norm(q - x) < best.d2) {
        best = {x, squared_norm(q - x), 0};
        landed = t;
      }
    }
    best.corner = landed[0];
    for (const VertexIndex k : landed) {
      const double d2 = squared_norm(in[k] - best.point);
      const double best_d2 = squared_norm(in[best.corner] - best.point);
      if (d2 < best_d2 || (d2 == best_d2 && k < best.corner)) best.corner = k;
    }
    return best;
  };
  std::vector<VertexIndex> c(n, 0);
  const auto upright = [&](const Triangle& t, const std::vector<Vec3>& p) {
    const Vec3 direction = (normal[c[t[0]]] + normal[c[t[1]]]) + normal[c[t[2]]];
    return dot(cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]), direction) > 0.0;
  };
  // 5.4's inverted face: against the input triangle nearest to the centroid, found by the hierarchy
  // (metrics_triangle_bvh_test proves it answers as a brute-force scan does), the dot product written out.
  const metrics::TriangleBvh input_triangles(input);
  const auto inverted = [&](const Triangle& t, const std::vector<Vec3>& p) {
    const Vec3 g = (p[t[0]] + p[t[1]] + p[t[2]]) / 3.0;
    const std::array<Vec3, 3> r = input_triangles.corners(input_triangles.nearest(g).triangle);
    return dot(cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]), cross(r[1] - r[0], r[2] - r[0])) < 0.0;
  };
  std::size_t refused_as_inverted = 0;
  const double reach = 0.25 * target_edge_by_the_formula(input, mesh.triangles.size());
  const auto worst_cosine = [&](std::size_t v, const std::vector<Vec3>& q) {
    double worst = 0.0;
    for (const Triangle& t : faces_around[v]) worst = std::max(worst, largest_cosine_by_the_formula(q[t[0]], q[t[1]], q[t[2]]));
    return worst;
  };
  // Evaluates the candidate by trying it: v at x with correspondence k, then restores v; the angle rule
  // applies to the relaxed proposal only, the reach to a tip's every candidate.
  const auto safe = [&](std::size_t v, const Vec3& x, VertexIndex k, std::vector<Vec3>& q, bool keep_angles) {
    const bool within_reach = !tip[v] || squared_norm(x - in[input_index[v]]) <= reach * reach;
    const Vec3 position = q[v];
    const VertexIndex correspondence = c[v];
    std::vector<bool> was_upright;
    std::vector<bool> was_inverted;
    for (const Triangle& t : faces_around[v]) {
      was_upright.push_back(upright(t, q));
      was_inverted.push_back(inverted(t, q));
    }
    const double worst_before = worst_cosine(v, q);
    q[v] = x;
    c[v] = k;
    bool ok = within_reach && (!keep_angles || worst_cosine(v, q) <= worst_before);
    bool inverts = false;
    for (std::size_t f = 0; f < faces_around[v].size(); ++f) {
      const Triangle& t = faces_around[v][f];
      if (numeric::is_degenerate(q[t[0]], q[t[1]], q[t[2]]) || (was_upright[f] && !upright(t, q))) ok = false;
      if (!was_inverted[f] && inverted(t, q)) inverts = true;
    }
    q[v] = position;
    c[v] = correspondence;
    if (ok && inverts) ++refused_as_inverted;
    return ok && !inverts;
  };
  std::size_t regularity_only_flips = 0;
  std::size_t repair_flips = 0;
  std::size_t cap_flips = 0;
  // 0.3's cap at corner o of face (o, a, b), written out again: the angle at o above about 140 degrees.
  const auto cap = [](const Vec3& o, const Vec3& a, const Vec3& b) {
    const Vec3 u = a - o;
    const Vec3 v = b - o;
    return dot(u, v) < -0.766 * std::sqrt(dot(u, u) * dot(v, v));
  };
  // 5.5.1 on the directed-edge map.
  const auto flip_pass = [&](const std::vector<Vec3>& p, bool last) {
    std::vector<std::pair<VertexIndex, VertexIndex>> pairs;
    for (const auto& [edge, unused] : third) {
      if (edge.first < edge.second) pairs.push_back(edge);
    }
    std::vector<std::size_t> valence(n);
    for (std::size_t v = 0; v < n; ++v) valence[v] = ring[v].size();
    std::size_t flips = 0;
    for (const auto& [x, y] : pairs) {
      if (!third.contains({x, y})) continue;
      const VertexIndex o1 = third.at({x, y});
      const VertexIndex o2 = third.at({y, x});
      if (valence[x] < 6 || valence[y] < 6 || valence[o1] > 6 || valence[o2] > 6) continue;
      if (third.contains({o1, o2}) || third.contains({o2, o1})) continue;
      const std::array<Triangle, 4> faces{canonical({x, y, o1}), canonical({y, x, o2}), canonical({o2, y, o1}),
                                          canonical({o1, x, o2})};
      std::array<Vec3, 4> unit{};
      std::array<double, 4> cosine{};
      for (std::size_t f = 0; f < 4; ++f) {
        const Triangle& t = faces[f];
        const Vec3 area = cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
        if (norm(area) > 0.0) unit[f] = area / norm(area);
        cosine[f] = largest_cosine_by_the_formula(p[t[0]], p[t[1]], p[t[2]]);
      }
      const auto degenerate = [&](const Triangle& t) { return numeric::is_degenerate(p[t[0]], p[t[1]], p[t[2]]); };
      if (degenerate(faces[2]) || degenerate(faces[3])) continue;
      const double beta = options.flip_flatness;
      // A repair flip (one old face inverted) asks only that the new faces be flat to each other.
      const bool repairs = inverted(faces[0], p) || inverted(faces[1], p);
      // A cap flip (exactly one old face a cap at its opposite vertex, neither inverted) judges the new
      // faces against the other old face only.
      const bool cap1 = !repairs && cap(p[o1], p[x], p[y]);
      const bool cap2 = !repairs && cap(p[o2], p[y], p[x]);
      const bool caps = cap1 != cap2;
      if (repairs) {
        if (!(dot(unit[2], unit[3]) >= beta)) continue;
      } else if (caps) {
        const Vec3& other = cap1 ? unit[1] : unit[0];
        if (!(dot(unit[2], unit[3]) >= beta && dot(unit[2], other) >= beta && dot(unit[3], other) >= beta)) continue;
      } else {
        if (!(dot(unit[0], unit[1]) >= beta)) continue;
        if (!(dot(unit[2], unit[0]) >= beta && dot(unit[2], unit[1]) >= beta && dot(unit[3], unit[0]) >= beta &&
              dot(unit[3], unit[1]) >= beta)) {
          continue;
        }
      }
      if (!upright(faces[2], p) || !upright(faces[3], p)) continue;
      const bool inverts = inverted(faces[2], p) || inverted(faces[3], p);
      // Rule 6's regularity branch (not in the last pass), counted as the number of the four vertices whose
      // valence is not 6 (what the deviation is under rule 1), rather than by the formula the
      // implementations share.
      const auto irregular = [](std::array<std::size_t, 4> d) {
        return std::count_if(d.begin(), d.end(), [](std::size_t k) { return k != 6; });
      };
      const bool regularises =
          !last && irregular({valence[x] - 1, valence[y] - 1, valence[o1] + 1, valence[o2] + 1}) <
                       irregular({valence[x], valence[y], valence[o1], valence[o2]});
      const bool raises_angle = std::max(cosine[2], cosine[3]) < std::max(cosine[0], cosine[1]);
      if (!repairs && !raises_angle && !regularises) continue;
      if (inverts) {
        ++refused_as_inverted;
        continue;
      }
      if (repairs) {
        ++repair_flips;
      } else {
        if (caps) ++cap_flips;
        if (!raises_angle) ++regularity_only_flips;
      }
      for (const auto& e : {std::pair{x, y}, {y, o1}, {o1, x}, {y, x}, {x, o2}, {o2, y}}) third.erase(e);
      third[{o2, y}] = o1;
      third[{y, o1}] = o2;
      third[{o1, o2}] = y;
      third[{o1, x}] = o2;
      third[{x, o2}] = o1;
      third[{o2, o1}] = x;
      --valence[x];
      --valence[y];
      ++valence[o1];
      ++valence[o2];
      ++flips;
    }
    rebuild();
    return flips;
  };

  for (std::size_t v = 0; v < n; ++v) {
    if (fixed[v] || crease[v]) {
      c[v] = input_index[v];
      continue;
    }
    // 5.4: the nearest corner of the input triangle nearest to P(v), by a scan of every input triangle
    // ranked by (squared distance, sorted corners, soup order).
    const Vec3& q = mesh.positions[v];
    double best_d2 = std::numeric_limits<double>::infinity();
    Triangle best_sorted{};
    Triangle nearest{};
    Vec3 point{};
    for (const Triangle& face : input.triangles) {
      const Triangle t = canonical(face);
      const Vec3 x = numeric::closest_point_on_triangle(q, in[t[0]], in[t[1]], in[t[2]]);
      const double d2 = squared_norm(q - x);
      if (d2 < best_d2 || (d2 == best_d2 && sorted(t) < best_sorted)) {
        best_d2 = d2;
        best_sorted = sorted(t);
        nearest = t;
        point = x;
      }
    }
    c[v] = nearest[0];
    for (const VertexIndex k : nearest) {
      const double d2 = squared_norm(in[k] - point);
      const double best_corner_d2 = squared_norm(in[c[v]] - point);
      if (d2 < best_corner_d2 || (d2 == best_corner_d2 && k < c[v])) c[v] = k;
    }
  }
  Recomputed out{mesh.positions, {}, {}, 0, 0, 0, 0, 0, {}, {}, 0};
  const auto count_reversed_now = [&](const std::vector<Vec3>& p) {
    out.inverted.push_back(static_cast<std::size_t>(
        std::count_if(triangles.begin(), triangles.end(), [&](const Triangle& t) { return inverted(t, p); })));
    return static_cast<std::size_t>(std::count_if(triangles.begin(), triangles.end(),
                                                  [&](const Triangle& t) { return !upright(t, p); }));
  };
  out.reversed.push_back(count_reversed_now(out.positions));
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    out.flips += flip_pass(out.positions, false);
    out.reversed.push_back(count_reversed_now(out.positions));
    out.moved_on.push_back(triangles);
    const std::vector<Vec3> p = out.positions;
    std::vector<Landing> proposed(n);
    for (std::size_t v = 0; v < n; ++v) {
      if (fixed[v]) continue;
      Vec3 m{};
      for (const VertexIndex w : ring[v]) m = m + p[w];
      m = m / static_cast<double>(ring[v].size());
      if (crease[v]) {
        // 5.5.2 for a crease vertex: the step at slide_speed, then the nearer of its two segment points.
        const Vec3 t = p[v] + options.slide_speed * (m - p[v]);
        const auto segment_point = [&](const Vec3& a, const Vec3& b) {
          const double length2 = dot(b - a, b - a);
          if (length2 == 0.0) return a;
          const double along = std::clamp(dot(t - a, b - a) / length2, 0.0, 1.0);
          return a + along * (b - a);
        };
        const Vec3 first = segment_point(in[input_index[v]], in[(*crease[v])[0]]);
        const Vec3 second = segment_point(in[input_index[v]], in[(*crease[v])[1]]);
        proposed[v] = {squared_norm(t - second) < squared_norm(t - first) ? second : first, 0, c[v]};
        continue;
      }
      const Vec3 d = m - p[v];
      const Vec3& normal_v = normal[c[v]];
      proposed[v] = land(p[v] + options.speed * (d - dot(d, normal_v) * normal_v), c[v]);
    }
    std::vector<Vec3>& q = out.positions;
    for (std::size_t v = 0; v < n; ++v) {
      if (fixed[v]) continue;
      if (safe(v, proposed[v].point, proposed[v].corner, q, true)) {
        q[v] = proposed[v].point;
        c[v] = proposed[v].corner;
        continue;
      }
      if (crease[v]) {  // no second candidate: it stays on its crease
        ++out.rejected_moves;
        continue;
      }
      const Landing fallback = land(q[v], c[v]);
      if (safe(v, fallback.point, fallback.corner, q, false)) {
        q[v] = fallback.point;
        c[v] = fallback.corner;
      } else {
        ++out.rejected_moves;
      }
    }
    out.reversed.push_back(count_reversed_now(out.positions));
  }
  if (options.iterations > 0) {
    out.flips += flip_pass(out.positions, true);
    out.reversed.push_back(count_reversed_now(out.positions));
  }
  out.triangles = triangles;
  out.regularity_only_flips = regularity_only_flips;
  out.repair_flips = repair_flips;
  out.cap_flips = cap_flips;
  out.refused_as_inverted = refused_as_inverted;
  return out;
}

//! What the guard promises for each single move (ALGORITHM.md 5.6), seen from outside: `from` and `to`
//! are the positions after k and k + 1 iterations. Vertices are accepted in ascending index, so in
//! between, face (a, b, c) passed through the states where its corners below some index had moved; no
//! state a move produced is degenerate.
void check_single_moves(const std::vector<Vec3>& from, const std::vector<Vec3>& to, const std::vector<Triangle>& faces) {
  for (const Triangle& t : faces) {
    Triangle order = t;
    std::sort(order.begin(), order.end());
    std::array<Vec3, 3> state{from[t[0]], from[t[1]], from[t[2]]};
    for (const VertexIndex moved : order) {
      const std::size_t k = static_cast<std::size_t>(std::find(t.begin(), t.end(), moved) - t.begin());
      if (to[moved] == from[moved]) continue;
      state[k] = to[moved];
      RC_ASSERT(!numeric::is_degenerate(state[0], state[1], state[2]));
    }
  }
}

//! The features of a pipeline mesh and the input they came from, which both checks below need.
struct PipelineStart {
  const TriangleSoup& input;
  const InputSurface& surface;
  const BruteForceCreases& classes;  // per input vertex, so per handle below the input's vertex count
  const Mesh& decimated;
  const MeshState& before;
};

//! Enhancement without the length pass: everything 5.6 promises about the enhanced mesh, and the same
//! result, bit for bit, from enhance_by_the_formulas (which knows no length pass: with it off the
//! vertex set and the face count never change, and enhancement is what it was before 5.5.0).
void check_without_length_pass(const PipelineStart& start) {
  const TriangleSoup& input = start.input;
  const TriangleSoup& before = start.before.soup;
  EnhanceOptions options;
  options.equalise_lengths = false;
  Mesh mesh = start.decimated;
  const EnhanceResult result = enhance(mesh, start.surface, options);
  const MeshState after = state_of(mesh);
  RC_ASSERT(result.collapses == 0U);
  RC_ASSERT(result.splits == 0U);
  RC_ASSERT(after.handle == start.before.handle);
  RC_ASSERT(validate(after.soup).valid);
  RC_ASSERT(check_enhanced(start.before, after, input, start.classes, result) == 0U);

  const std::vector<VertexIndex>& input_index = start.before.handle;
  const Creases input_crease = start.classes.creases();
  std::vector<bool> fixed(input_index.size());
  std::vector<bool> tip(input_index.size());
  Creases crease(input_index.size());
  for (std::size_t k = 0; k < input_index.size(); ++k) {
    fixed[k] = start.classes.corner(input_index[k]);
    tip[k] = start.classes.tip(input_index[k]);
    if (input_index[k] < input_crease.size()) crease[k] = input_crease[input_index[k]];
  }
  const Recomputed recomputed = enhance_by_the_formulas(before, fixed, crease, tip, input, input_index, options);
  RC_ASSERT(recomputed.positions == after.soup.positions);
  RC_ASSERT(recomputed.triangles == after.soup.triangles);
  RC_ASSERT(recomputed.rejected_moves == result.rejected_moves);
  RC_ASSERT(recomputed.flips == result.flips);
  RC_ASSERT(recomputed.repair_flips == result.repair_flips);
  RC_ASSERT(recomputed.cap_flips == result.cap_flips);
  bool tip_moved = false;
  for (std::size_t k = 0; k < tip.size(); ++k) {
    tip_moved = tip_moved || (tip[k] && after.soup.positions[k] != before.positions[k]);
  }
  RC_CLASSIFY(tip_moved, "a tip moved within its reach");
  RC_CLASSIFY(recomputed.regularity_only_flips > 0, "flipped for regular valences only");
  RC_CLASSIFY(recomputed.repair_flips > 0, "flipped an inverted face away");
  RC_CLASSIFY(recomputed.cap_flips > 0, "cap flip");

  // A run of k iterations has the positions of the first k iterations of a longer one (flips move
  // nothing); the moves of iteration k ran on the faces after its flip pass.
  TriangleSoup previous = before;
  for (int k = 1; k <= options.iterations; ++k) {
    Mesh prefix = start.decimated;
    EnhanceOptions shorter = options;
    shorter.iterations = k;
    enhance(prefix, start.surface, shorter);
    const TriangleSoup current = to_soup(prefix);
    check_single_moves(previous.positions, current.positions, recomputed.moved_on[static_cast<std::size_t>(k - 1)]);
    previous = current;
  }
  RC_ASSERT(previous == after.soup);
  // 5.6: no flip pass and no iteration adds a reversed face.
  RC_ASSERT(std::is_sorted(recomputed.reversed.rbegin(), recomputed.reversed.rend()));
  RC_CLASSIFY(recomputed.reversed.back() < recomputed.reversed.front(), "reversed faces repaired");
  // 5.6: nor an inverted face (5.4), counted per flip pass and iteration, and on the meshes themselves by
  // a scan over every input triangle, as the quality metric defines it.
  RC_ASSERT(std::is_sorted(recomputed.inverted.rbegin(), recomputed.inverted.rend()));
  RC_ASSERT(verify::inverted_faces_by_brute_force(after.soup, input) <= verify::inverted_faces_by_brute_force(before, input));
  RC_CLASSIFY(recomputed.refused_as_inverted > 0, "refused only because a face would invert");
  RC_CLASSIFY(recomputed.inverted.back() < recomputed.inverted.front(), "inverted faces repaired");
}

//! Enhancement with the default options, length pass on: the promises of 5.6 after every number of
//! iterations up to the default. Iteration k of a longer run is the last iteration of a run of k (only
//! the final flip pass follows it there), so this shows that each length pass keeps them, and the
//! band stays the one of the faces at the start (F0 is counted once per enhancement). Returns the
//! default run's result.
EnhanceResult check_with_length_pass(const PipelineStart& start) {
  const std::size_t inverted_before = verify::inverted_faces_by_brute_force(start.before.soup, start.input);
  EnhanceResult result;
  std::size_t collapses = 0;
  std::size_t splits = 0;
  std::set<VertexIndex> gone;  // the vertices at the start that are gone after k - 1 iterations
  for (int k = 1; k <= EnhanceOptions{}.iterations; ++k) {
    Mesh mesh = start.decimated;
    EnhanceOptions options;
    options.iterations = k;
    result = enhance(mesh, start.surface, options);
    const MeshState after = state_of(mesh);
    RC_ASSERT(validate(after.soup).valid);
    RC_ASSERT(check_enhanced(start.before, after, start.input, start.classes, result) == 0U);
    // 5.6: inverted faces are a function of positions and connectivity, and no operation adds one.
    RC_ASSERT(verify::inverted_faces_by_brute_force(after.soup, start.input) <= inverted_before);
    // The first k iterations of this run are those of the run of k + 1.
    RC_ASSERT(result.collapses >= collapses);
    RC_ASSERT(result.splits >= splits);
    // A vertex once removed never comes back (a split appends a new slot), and each one removed in
    // iteration k, a crease vertex as any other, is one of that iteration's collapses.
    const std::set<VertexIndex> live(after.handle.begin(), after.handle.end());
    std::set<VertexIndex> gone_now;
    for (const VertexIndex h : start.before.handle) {
      if (!live.contains(h)) gone_now.insert(h);
    }
    RC_ASSERT(std::includes(gone_now.begin(), gone_now.end(), gone.begin(), gone.end()));
    RC_ASSERT(gone_now.size() - gone.size() <= result.collapses - collapses);
    gone = std::move(gone_now);
    collapses = result.collapses;
    splits = result.splits;
  }
  const bool crease_gone =
      std::any_of(gone.begin(), gone.end(), [&](VertexIndex h) { return start.classes.crease(h); });
  const bool tip_gone = std::any_of(gone.begin(), gone.end(), [&](VertexIndex h) { return start.classes.tip(h); });
  RC_CLASSIFY(result.collapses > 0, "collapsed a short edge");
  RC_CLASSIFY(result.splits > 0, "split a long edge");
  RC_CLASSIFY(crease_gone, "collapsed a crease vertex");
  RC_CLASSIFY(tip_gone, "collapsed a tip");
  return result;
}

//! The whole reference pipeline on `input` (conversion, decimation with the features pinned), then
//! enhancement without and with the length pass. Returns the default enhancement's result for
//! classification.
EnhanceResult check_pipeline(const TriangleSoup& input) {
  const BruteForceCreases classes = verify::brute_force_creases(input, 0.15);
  Mesh mesh = to_openmesh(input);
  convert_to_567(mesh);
  DecimateOptions decimate_options;
  decimate_options.target_faces = input.triangles.size();
  decimate_options.pinned = feature_vertices(input, 0.15);
  const InputSurface surface(input, 0.15);
  decimate_options.surface = &surface;
  decimate(mesh, decimate_options);
  const MeshState before = state_of(mesh);
  RC_ASSERT(validate(before.soup).valid);
  // Conversion and decimation leave every vertex on the input (ALGORITHM.md 3.4, 4.3), so that the
  // guard's refusals below never strand one off it.
  RC_ASSERT(verify::positions_off_surface(before.soup, input).empty());
  const PipelineStart start{input, surface, classes, mesh, before};
  check_without_length_pass(start);
  const EnhanceResult result = check_with_length_pass(start);
  RC_CLASSIFY(result.sliding_vertices > 0, "crease vertices slide");
  RC_CLASSIFY(result.tip_vertices > 0, "has tips");
  return result;
}

// Without the degeneracy test (measured by disabling the earlier fold guard, which had the same one),
// about one pipeline run in two hundred ended with a zero-area face (validate fails) and one in twenty
// with a degenerate one; these three properties run 300 cases between them, enough to see both.
RC_GTEST_PROP(Enhance, WholePipelineOnClosedMeshesStaysValid, ()) {
  const EnhanceResult result = check_pipeline(*rc::gen::resize(25, verify::closed_mesh()));
  RC_CLASSIFY(result.rejected_moves > 0, "guard refused a move");
  RC_CLASSIFY(result.flips > 0, "flipped");
}

RC_GTEST_PROP(Enhance, WholePipelineOnStressMeshesStaysValid, ()) {
  const EnhanceResult result = check_pipeline(*rc::gen::resize(25, verify::stress_mesh()));
  RC_CLASSIFY(result.rejected_moves > 0, "guard refused a move");
  RC_CLASSIFY(result.flips > 0, "flipped");
}

RC_GTEST_PROP(Enhance, WholePipelineOnAnyMeshesStaysValid, ()) {
  const EnhanceResult result = check_pipeline(*rc::gen::resize(25, verify::any_mesh()));
  RC_CLASSIFY(result.rejected_moves > 0, "guard refused a move");
  RC_CLASSIFY(result.flips > 0, "flipped");
}

// The new roles of 5.5.0 at work, each operation seen on its own. A length pass whose face band allows
// only one collapse (min_faces three below the live faces, no split) or only one split performs the first
// operation that passes, on the mesh as it is, so the mesh before and after show exactly what it did:
// the removed vertex and its survivor (the vertex that took its place in its faces), or the edge split
// (the vertex pair that stopped being an edge and whose landed midpoint the new vertex is at). Each is
// held to the roles' table of ALGORITHM.md 5.5.0, written out here, with the roles from the brute-force
// classification (verify/support/brute_force_creases; a tip is free): a fixed vertex is never removed; a
// crease vertex only into a feature vertex along a crease edge of the mesh (the dot product of its two
// faces' unit normals below the rigidity); a free vertex, a tip too, into its larger free neighbour or
// into a feature; a feature survivor keeps its position and correspondence bit for bit and no other
// vertex moves; no edge with exactly one feature endpoint is split, one between two features only off a
// crease edge of the mesh; and the mesh stays valid, 5-6-7 and of its Euler characteristic, with no more
// inverted faces than before.

bool same_bits(const Vec3& a, const Vec3& b) {
  return std::bit_cast<std::array<std::uint64_t, 3>>(a) == std::bit_cast<std::array<std::uint64_t, 3>>(b);
}

//! A mesh by vertex handle: positions of the live vertices, the faces (canonical rotation) as directed
//! edges, each to the third corner of its face.
struct Snapshot {
  std::map<VertexIndex, Vec3> at;
  std::map<std::pair<VertexIndex, VertexIndex>, VertexIndex> third;
  std::size_t slots = 0;
  TriangleSoup soup;
  bool edge(VertexIndex a, VertexIndex b) const { return third.contains({a, b}); }
  std::set<Triangle> faces() const {
    std::set<Triangle> out;
    for (const auto& [e, c] : third) {
      if (e.first < e.second && e.first < c) out.insert({e.first, e.second, c});
    }
    return out;
  }
  std::set<VertexIndex> ring(VertexIndex v) const {
    std::set<VertexIndex> out;
    for (const auto& [e, c] : third) {
      if (e.first == v) out.insert(e.second);
    }
    return out;
  }
  //! Whether (a, b) is a crease edge of this mesh: its two faces' unit normals, canonical corners.
  bool crease_edge(VertexIndex a, VertexIndex b, double rigidity) const {
    const auto normal = [&](Triangle t) {
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
      return numeric::unit_normal(at.at(t[0]), at.at(t[1]), at.at(t[2]));
    };
    return dot(normal({a, b, third.at({a, b})}), normal({b, a, third.at({b, a})})) < rigidity;
  }
};

Snapshot snapshot(const Mesh& mesh) {
  const MeshState state = state_of(mesh);
  Snapshot s;
  s.slots = state.slots;
  s.soup = state.soup;
  for (std::size_t k = 0; k < state.handle.size(); ++k) s.at[state.handle[k]] = state.soup.positions[k];
  for (const Triangle& t : state.soup.triangles) {
    for (std::size_t k = 0; k < 3; ++k) {
      s.third[{state.handle[t[k]], state.handle[t[(k + 1) % 3]]}] = state.handle[t[(k + 2) % 3]];
    }
  }
  return s;
}

struct ProbeCounts {
  std::size_t tips_removed = 0;
  std::size_t tips_placed = 0;  // collapses whose survivor was a tip and moved
  std::size_t free_into_free = 0;
  std::size_t free_into_feature = 0;
  std::size_t crease_into_feature = 0;
  std::size_t free_splits = 0;
  std::size_t feature_splits = 0;
};

//! What a length pass needs, set up as enhance() sets it up before its first iteration (5.4, 5.5.0).
struct PassState {
  const InputSurface& surface;
  BruteForceCreases classes;
  std::vector<Vec3> normals;
  InversionCheck inversion;
  LengthTargets targets;
  std::vector<VertexIndex> correspondence;
  std::size_t live_faces = 0;

  PassState(const Mesh& mesh, const InputSurface& s, const TriangleSoup& input)
      : surface(s), classes(verify::brute_force_creases(input, s.rigidity())),
        normals(numeric::vertex_normals(s.stars())), inversion(s), correspondence(mesh.n_vertices(), 0) {
    for (const auto v : mesh.vertices()) {
      const auto i = static_cast<VertexIndex>(v.idx());
      correspondence[i] =
          classes.length_role(i) != LengthRole::kFree ? i : s.nearest_corner(to_vec3(mesh.point(v)));
    }
    for ([[maybe_unused]] const auto f : mesh.faces()) ++live_faces;
    targets = length_targets(s.area(), live_faces);
  }
};

//! One pass allowed a single collapse (`collapse`) or a single split; checks what it did, counts it in
//! `counts` and returns whether it did anything.
bool probe_one_operation(Mesh& mesh, PassState& pass, bool collapse, const TriangleSoup& input, ProbeCounts& counts) {
  const Snapshot before = snapshot(mesh);
  const std::vector<VertexIndex> correspondence_before = pass.correspondence;
  const std::size_t inverted_before = verify::inverted_faces_by_brute_force(before.soup, input);
  LengthTargets band = pass.targets;
  if (collapse) {
    band.min_faces = pass.live_faces - 3;  // one collapse leaves live_faces - 2 < min_faces + 2
    band.max_faces = 0;
  } else {
    band.min_faces = pass.live_faces + 10;
    band.max_faces = pass.live_faces + 2;  // one split leaves live_faces + 2 > max_faces - 2
  }
  EnhanceResult result;
  length_pass(mesh, pass.surface, pass.normals, pass.inversion, band, pass.correspondence, pass.live_faces, result);
  const Snapshot after = snapshot(mesh);
  RC_ASSERT(result.collapses + result.splits <= 1U);
  RC_ASSERT((collapse ? result.splits : result.collapses) == 0U);
  if (result.collapses + result.splits == 0) {
    RC_ASSERT(after.slots == before.slots);
    RC_ASSERT(after.third == before.third);
    RC_ASSERT(pass.correspondence == correspondence_before);
    for (const auto& [v, p] : before.at) RC_ASSERT(same_bits(after.at.at(v), p));
    return false;
  }
  RC_ASSERT(validate(after.soup).valid);
  RC_ASSERT(is_567(after.soup));
  RC_ASSERT(verify::euler_characteristic(after.soup) == verify::euler_characteristic(before.soup));
  RC_ASSERT(verify::inverted_faces_by_brute_force(after.soup, input) <= inverted_before);
  const std::size_t face_count = collapse ? before.soup.triangles.size() - 2 : before.soup.triangles.size() + 2;
  RC_ASSERT(after.soup.triangles.size() == face_count);
  const double rigidity = pass.surface.rigidity();
  // Every vertex but the one an operation places keeps its position and correspondence bit for bit.
  const auto others_unchanged = [&](VertexIndex placed) {
    for (const auto& [v, p] : after.at) {
      if (v == placed || !before.at.contains(v)) continue;
      RC_ASSERT(same_bits(p, before.at.at(v)));
      RC_ASSERT(pass.correspondence[v] == correspondence_before[v]);
    }
  };
  if (collapse) {
    RC_ASSERT(after.slots == before.slots);
    std::vector<VertexIndex> gone;
    for (const auto& [v, p] : before.at) {
      if (!after.at.contains(v)) gone.push_back(v);
    }
    RC_ASSERT(gone.size() == 1U);
    const VertexIndex x = gone[0];
    // The survivor s took x's place: the faces afterwards are those before with the two on (x, s) gone and
    // x replaced by s in the others, or that with one spoke (s, w) flipped (two faces out, two in). A
    // collapse into s with a spoke flip can make the faces that a plain collapse into another neighbour
    // makes, so the faces alone may leave two candidates; the collapse keeps the rules when one of them,
    // with the positions, does.
    const std::set<Triangle> faces_after = after.faces();
    const LengthRole removed = pass.classes.length_role(x);
    RC_ASSERT(removed != LengthRole::kFixed);
    std::vector<LengthRole> consistent;  // the roles of the candidates that keep the rules
    for (const VertexIndex s : before.ring(x)) {
      std::set<Triangle> collapsed;
      for (Triangle t : before.faces()) {
        const bool has_x = std::find(t.begin(), t.end(), x) != t.end();
        if (has_x && std::find(t.begin(), t.end(), s) != t.end()) continue;
        std::replace(t.begin(), t.end(), x, s);
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        collapsed.insert(t);
      }
      std::vector<Triangle> differ;
      std::set_symmetric_difference(collapsed.begin(), collapsed.end(), faces_after.begin(), faces_after.end(),
                                    std::back_inserter(differ));
      if (!differ.empty() && differ.size() != 4) continue;
      const LengthRole survivor = pass.classes.length_role(s);
      bool keeps = norm(before.at.at(s) - before.at.at(x)) < pass.targets.shortest;
      if (removed == LengthRole::kCrease) {
        keeps = keeps && survivor != LengthRole::kFree && before.crease_edge(x, s, rigidity);
      } else if (survivor == LengthRole::kFree) {
        keeps = keeps && x < s;  // neither a feature: the smaller into the larger
      }
      if (survivor != LengthRole::kFree) {
        keeps = keeps && same_bits(after.at.at(s), before.at.at(s)) && pass.correspondence[s] == correspondence_before[s];
      }
      for (const auto& [v, p] : after.at) {
        if (v != s && !(same_bits(p, before.at.at(v)) && pass.correspondence[v] == correspondence_before[v])) keeps = false;
      }
      if (keeps) consistent.push_back(survivor);
    }
    RC_ASSERT(!consistent.empty());
    const bool into_feature = std::none_of(consistent.begin(), consistent.end(),
                                           [](LengthRole r) { return r == LengthRole::kFree; });
    const bool into_free = std::all_of(consistent.begin(), consistent.end(),
                                       [](LengthRole r) { return r == LengthRole::kFree; });
    if (removed == LengthRole::kCrease) {
      ++counts.crease_into_feature;
    } else if (into_feature) {
      ++counts.free_into_feature;
    } else if (into_free) {
      ++counts.free_into_free;
    }
    counts.tips_removed += pass.classes.tip(x) ? 1U : 0U;
    for (const auto& [v, p] : after.at) {
      counts.tips_placed += pass.classes.tip(v) && !same_bits(p, before.at.at(v)) ? 1U : 0U;
    }
    return true;
  }
  RC_ASSERT(after.slots == before.slots + 1);
  const auto n = static_cast<VertexIndex>(before.slots);
  RC_ASSERT(after.at.contains(n));
  RC_ASSERT(pass.classes.length_role(n) == LengthRole::kFree);
  for (const auto& [v, p] : before.at) RC_ASSERT(after.at.contains(v));
  others_unchanged(n);
  // The edge split: a pair (a, b) of n's neighbours that was an edge and is not one now, with n at its
  // landed midpoint, and the faces afterwards those before with the two on (a, b) replaced by the four
  // split faces and one flip (two faces out, two in). When n's landing is clamped to a star's rim, the
  // link edge its flip took away can have the same landed midpoint and the faces of the other reading
  // (split it, flip the first); the split keeps the rules when one reading does.
  const std::set<Triangle> faces_after = after.faces();
  const std::set<VertexIndex> ring = after.ring(n);
  std::vector<bool> consistent_free;  // per reading that keeps the rules: whether its endpoints are free
  for (const VertexIndex a : ring) {
    for (const VertexIndex b : ring) {
      if (a >= b || !before.edge(a, b) || after.edge(a, b)) continue;
      const numeric::StarLanding m = land_midpoint(pass.surface.stars(), before.at.at(a), correspondence_before[a],
                                                   before.at.at(b), correspondence_before[b]);
      if (!same_bits(m.point, after.at.at(n)) || m.corner != pass.correspondence[n]) continue;
      const VertexIndex c = before.third.at({a, b});
      const VertexIndex d = before.third.at({b, a});
      std::set<Triangle> split = before.faces();
      for (Triangle t : {Triangle{a, b, c}, Triangle{b, a, d}}) {
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        split.erase(t);
      }
      for (Triangle t : {Triangle{a, n, c}, Triangle{n, b, c}, Triangle{b, n, d}, Triangle{n, a, d}}) {
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        split.insert(t);
      }
      std::vector<Triangle> differ;
      std::set_symmetric_difference(split.begin(), split.end(), faces_after.begin(), faces_after.end(),
                                    std::back_inserter(differ));
      if (differ.size() != 4) continue;
      const bool a_free = pass.classes.length_role(a) == LengthRole::kFree;
      const bool b_free = pass.classes.length_role(b) == LengthRole::kFree;
      const bool keeps = norm(before.at.at(b) - before.at.at(a)) > pass.targets.longest && a_free == b_free &&
                         (a_free || !before.crease_edge(a, b, rigidity));
      if (keeps) consistent_free.push_back(a_free);
    }
  }
  RC_ASSERT(!consistent_free.empty());
  if (std::all_of(consistent_free.begin(), consistent_free.end(), [](bool f) { return f; })) ++counts.free_splits;
  if (std::none_of(consistent_free.begin(), consistent_free.end(), [](bool f) { return f; })) ++counts.feature_splits;
  return true;
}

//! Up to `steps` single collapses, then up to `steps` single splits, from `mesh` as enhancement starts.
ProbeCounts probe_length_pass(const Mesh& start, const InputSurface& surface, const TriangleSoup& input, int steps) {
  Mesh mesh = start;
  PassState pass(mesh, surface, input);
  ProbeCounts counts;
  for (int i = 0; i < steps && probe_one_operation(mesh, pass, true, input, counts); ++i) {
  }
  for (int i = 0; i < steps && probe_one_operation(mesh, pass, false, input, counts); ++i) {
  }
  return counts;
}

//! The pipeline to enhancement's start on `input` (conversion, decimation to the input's face count with
//! the features pinned), as check_pipeline runs it.
Mesh decimated_for_enhancement(const TriangleSoup& input, const InputSurface& surface) {
  Mesh mesh = to_openmesh(input);
  convert_to_567(mesh);
  DecimateOptions decimate_options;
  decimate_options.target_faces = input.triangles.size();
  decimate_options.pinned = surface.features();
  decimate_options.surface = &surface;
  decimate(mesh, decimate_options);
  return mesh;
}

RC_GTEST_PROP(Enhance, LengthPassRolesOneOperationAtATime, ()) {
  const TriangleSoup input = *rc::gen::oneOf(verify::sharp_box(), verify::crowded_crease_box(), verify::cones(),
                                             rc::gen::resize(25, verify::any_mesh()));
  const InputSurface surface(input, *rc::gen::element(0.15, 0.5, 0.9));
  const Mesh mesh = decimated_for_enhancement(input, surface);
  RC_ASSERT(validate(to_soup(mesh)).valid);
  const ProbeCounts counts = probe_length_pass(mesh, surface, input, 40);
  RC_CLASSIFY(counts.tips_removed > 0, "a tip removed");
  RC_CLASSIFY(counts.tips_placed > 0, "a tip placed");
  RC_CLASSIFY(counts.free_into_free > 0, "free into free");
  RC_CLASSIFY(counts.free_into_feature > 0, "free into a feature");
  RC_CLASSIFY(counts.crease_into_feature > 0, "crease vertex into a feature");
  RC_CLASSIFY(counts.free_splits > 0, "split between free vertices");
  RC_CLASSIFY(counts.feature_splits > 0, "split between features");
}

// The theorem with the new operations running, through the whole reference pipeline (conversion, decimation
// with the features pinned, the default enhancement): the promises of 5.6 (check_enhanced: fixed vertices
// bitwise unmoved, crease vertices on their slide domains or collapsed, tips on the input or collapsed, the
// vertex and face counts, the
// Euler characteristic; every valence in 5..7, validity, no new inverted face), and the new operations do
// happen. Two families, 100 cases each (1000 in the soak): boxes whose long edges are crowded with crease
// vertices (rigidity 0.15), where enhancement removes a crease vertex in at least 7% of the cases (measured
// 19% over the default run's 100, 19% and 13% over 300 cases of seeds 567 and 1234), and generated closed
// meshes (rapidcheck size 15) at rigidity 0.9 (every vertex whose faces bend by more than about 26 degrees
// is a feature), where the first length pass, taken one operation at a time (up to 40 collapses, then 40
// splits), collapses a free vertex into a feature in at least 5% (measured 9% over the default run's 100,
// 10% for seed 1234; 11% and 10% over 300 cases at size 25). The collapses need 5-5 or 5-6 edges (or a
// spoke flip) and shape-keeping faces, so most short edges at features stay; the shares printed are those
// of the run.
struct Shares {
  std::size_t cases = 0, crease_removed = 0, free_into_feature = 0, crease_into_feature = 0, feature_splits = 0;
  double share(std::size_t k) const { return verify::percent(k, cases); }
};

Shares run_pipeline_with_length_pass(const rc::Gen<TriangleSoup>& inputs, double rigidity, const char* name) {
  Shares shares;
  const bool passed = rc::check(name, [&] {
    const TriangleSoup input = *inputs;
    const InputSurface surface(input, rigidity);
    const BruteForceCreases classes = verify::brute_force_creases(input, rigidity);
    const Mesh decimated = decimated_for_enhancement(input, surface);
    const MeshState before = state_of(decimated);
    RC_ASSERT(validate(before.soup).valid);
    Mesh mesh = decimated;
    const EnhanceResult result = enhance(mesh, surface, {});
    const MeshState after = state_of(mesh);
    RC_ASSERT(validate(after.soup).valid);
    if (is_567(before.soup)) RC_ASSERT(is_567(after.soup));
    std::size_t removed = 0;
    RC_ASSERT(check_enhanced(before, after, input, classes, result, &removed) == 0U);
    RC_ASSERT(verify::inverted_faces_by_brute_force(after.soup, input) <=
              verify::inverted_faces_by_brute_force(before.soup, input));
    const ProbeCounts counts = probe_length_pass(decimated, surface, input, 40);
    ++shares.cases;
    shares.crease_removed += removed > 0 ? 1U : 0U;
    shares.free_into_feature += counts.free_into_feature > 0 ? 1U : 0U;
    shares.crease_into_feature += counts.crease_into_feature > 0 ? 1U : 0U;
    shares.feature_splits += counts.feature_splits > 0 ? 1U : 0U;
  });
  EXPECT_TRUE(passed);
  std::printf("%s, %zu cases: a crease vertex removed by enhancement in %.0f%%; one operation at a time, a free "
              "vertex collapsed into a feature in %.0f%%, a crease vertex into a feature in %.0f%%, an edge "
              "between two features split in %.0f%%\n",
              name, shares.cases, shares.share(shares.crease_removed), shares.share(shares.free_into_feature),
              shares.share(shares.crease_into_feature), shares.share(shares.feature_splits));
  return shares;
}

TEST(Enhance, LengthPassRemovesCreaseVerticesOnCrowdedCreases) {
  const Shares shares = run_pipeline_with_length_pass(verify::crowded_crease_box(), 0.15, "crowded crease boxes");
  ASSERT_GT(shares.cases, 0U);
  EXPECT_GE(shares.share(shares.crease_removed), 7.0);
}

TEST(Enhance, LengthPassCollapsesFreeVerticesIntoFeatures) {
  const Shares shares =
      run_pipeline_with_length_pass(rc::gen::resize(15, verify::closed_mesh()), 0.9, "closed meshes at rigidity 0.9");
  ASSERT_GT(shares.cases, 0U);
  EXPECT_GE(shares.share(shares.free_into_feature), 5.0);
}

// Tips (5.2) through the reference pipeline (conversion, decimation with the features pinned) on inputs
// that have them (verify::inputs_with_tips: cones, generated meshes at rigidity 0.15): without the length
// pass every tip stays within its reach of its input position (check_enhanced, as nothing collapses), with
// it every tip is on the input or collapsed; both times tip_vertices counts the tips live at the start (by
// brute force). A tip moves in at least 30% of the cases (measured 71% over the default run's 100, 64-71%
// for seeds 1, 2 and 3) and the length pass collapses one in some (measured 9%; 5-11%).
TEST(Enhance, TipsMoveWithinTheirReachAndStayOnTheInput) {
  std::size_t cases = 0, moved = 0, collapsed = 0;
  const bool passed = rc::check("inputs with tips", [&] {
    const verify::InputAtRigidity input = *verify::inputs_with_tips();
    const InputSurface surface(input.soup, input.rigidity);
    const BruteForceCreases classes = verify::brute_force_creases(input.soup, input.rigidity);
    const Mesh decimated = decimated_for_enhancement(input.soup, surface);
    const MeshState before = state_of(decimated);
    RC_ASSERT(validate(before.soup).valid);
    bool tip_moved = false, tip_collapsed = false;
    for (const bool equalise_lengths : {false, true}) {
      Mesh mesh = decimated;
      EnhanceOptions options;
      options.equalise_lengths = equalise_lengths;
      const EnhanceResult result = enhance(mesh, surface, options);
      const MeshState after = state_of(mesh);
      RC_ASSERT(validate(after.soup).valid);
      RC_ASSERT(check_enhanced(before, after, input.soup, classes, result) == 0U);
      const std::set<VertexIndex> live(after.handle.begin(), after.handle.end());
      for (std::size_t k = 0; k < before.handle.size(); ++k) {
        const VertexIndex h = before.handle[k];
        if (!classes.tip(h)) continue;
        if (!live.contains(h)) {
          tip_collapsed = true;
        } else if (!equalise_lengths) {
          tip_moved = tip_moved || after.soup.positions[k] != before.soup.positions[k];
        }
      }
    }
    RC_CLASSIFY(tip_moved, "a tip moved");
    RC_CLASSIFY(tip_collapsed, "a tip collapsed");
    ++cases;
    moved += tip_moved ? 1U : 0U;
    collapsed += tip_collapsed ? 1U : 0U;
  });
  EXPECT_TRUE(passed);
  ASSERT_GT(cases, 0U);
  const auto share = [&](std::size_t k) { return verify::percent(k, cases); };
  std::printf("inputs with tips, %zu cases: a tip moved (no length pass) in %.0f%%, one collapsed by the length "
              "pass in %.0f%%\n",
              cases, share(moved), share(collapsed));
  EXPECT_GE(share(moved), 30.0);
  EXPECT_GT(collapsed, 0U);
}

RC_GTEST_PROP(Enhance, ResultDependsOnVertexIndicesAndPositionsOnly, ()) {
  const TriangleSoup input = *verify::closed_mesh();
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  std::uniform_real_distribution<double> offset(-0.2 * mean_edge_length(input), 0.2 * mean_edge_length(input));
  const std::vector<bool> feature = feature_vertices(input, 0.15);
  TriangleSoup moved = input;
  for (std::size_t i = 0; i < moved.positions.size(); ++i) {
    if (!feature[i]) moved.positions[i] = moved.positions[i] + Vec3{offset(rng), offset(rng), offset(rng)};
  }
  // The same surfaces with faces listed in another order and from another first corner.
  const auto shuffled = [&rng](TriangleSoup soup) {
    std::shuffle(soup.triangles.begin(), soup.triangles.end(), rng);
    for (Triangle& t : soup.triangles) std::rotate(t.begin(), t.begin() + static_cast<long>(rng() % 3), t.end());
    return soup;
  };
  Mesh a = to_openmesh(moved);
  Mesh b = to_openmesh(shuffled(moved));
  enhance(a, InputSurface(input, 0.15));
  enhance(b, InputSurface(shuffled(input), 0.15));
  RC_ASSERT(to_soup(a) == to_soup(b));
}

// The input is a tall tetrahedron; the mesh is the same tetrahedron with its apex A cut off into a small
// triangle u_b, u_c, u_d lifted half a unit above A, each u offset towards the base corner it is named
// after (B, C, D stay where they are):
//
//        side view                      top view, z = 4.5
//   z = 4.5   u_c  u_b      (towards C)  u_c
//               \ /                        \      (the cap triangle)
//   z = 4        A                   A .  u_b  (towards B)
//               / \                        /
//   z = 0      C   B        (towards D)  u_d
//
// Every relaxed cap vertex stays in A's vertex region (outside A, where the closest point of every star
// triangle is A itself), so all three propose exactly A, and the projection of where each is is A too.
// Accepting in ascending index, one cap vertex goes to A (not always the lowest: its faces with the base,
// such as A, C, u_c once u_b is at A, stand nearly upright, so the orientation rule may refuse the move);
// each of the others would then share a face with it at A (zero area): both are refused. Without the
// degeneracy test all three meet at A and the cap has zero area. With rigidity -1.5 no vertex is a feature
// (a dot product of unit normals is never below -1).
TEST(Enhance, GuardRefusesTheSecondVertexProjectedOntoACorner) {
  TriangleSoup input;
  input.positions = {{0, 0, 4}, {2, 0, 0}, {-1, 2, 0}, {-1, -2, 0}};
  input.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  ASSERT_TRUE(validate(input).valid);
  const Vec3 apex = input.positions[0];
  const std::array<Vec3, 3> cap{Vec3{0.4, 0, 4.5}, Vec3{-0.18, 0.36, 4.5}, Vec3{-0.18, -0.36, 4.5}};
  EnhanceOptions options;
  options.iterations = 1;
  // Each labelling gives the lowest cap index to another cap vertex.
  for (VertexIndex first = 0; first < 3; ++first) {
    const auto u = [first](VertexIndex k) { return static_cast<VertexIndex>(3 + (k + 3 - first) % 3); };
    TriangleSoup shape;
    shape.positions = {input.positions[1], input.positions[2], input.positions[3], {}, {}, {}};
    for (VertexIndex k = 0; k < 3; ++k) shape.positions[u(k)] = cap[k];
    const VertexIndex b = 0, c = 1, d = 2;
    shape.triangles = {{u(0), b, c},    {u(0), c, u(1)}, {u(1), c, d},    {u(1), d, u(2)},
                       {u(2), d, b},    {u(2), b, u(0)}, {u(0), u(1), u(2)}, {b, d, c}};
    ASSERT_TRUE(validate(shape).valid);

    Mesh mesh = to_openmesh(shape);
    const EnhanceResult result = enhance(mesh, InputSurface(input, -1.5), options);
    EXPECT_EQ(result.fixed_vertices, 0U);
    EXPECT_EQ(result.rejected_moves, 2U);
    const TriangleSoup after = to_soup(mesh);
    EXPECT_TRUE(validate(after).valid);
    std::size_t at_apex = 0;
    for (VertexIndex k = 3; k < 6; ++k) {
      if (after.positions[k] == apex) {
        ++at_apex;
      } else {
        EXPECT_EQ(after.positions[k], shape.positions[k]) << "cap vertex " << k << ", labelling " << first;
      }
    }
    EXPECT_EQ(at_apex, 1U) << "labelling " << first;

    Mesh longer = to_openmesh(shape);
    EnhanceOptions ten_iterations;
    ten_iterations.speed = 0.1;
    ten_iterations.iterations = 10;
    const EnhanceResult longer_result = enhance(longer, InputSurface(input, -1.5), ten_iterations);
    const TriangleSoup longer_after = to_soup(longer);
    EXPECT_GT(longer_result.rejected_moves, 0U);
    EXPECT_TRUE(validate(longer_after).valid);
    for (const Triangle& t : longer_after.triangles) {
      EXPECT_FALSE(numeric::is_degenerate(longer_after.positions[t[0]], longer_after.positions[t[1]],
                                          longer_after.positions[t[2]]));
    }
  }
}

// The input is the icosahedron; the mesh is the same icosahedron with vertex 0 moved onto the centre of a
// face (w, x, y) of its neighbour w that 0 is not a corner of, so that 0 has crossed over w and some faces
// around it face into the solid:
//
//        x                 x
//       / \               / \      before: 0 below the edge w-y
//      w---y      ->     w-0-y     after: 0 on face w, x, y, its faces with w stretched back over w
//      |  /              |  /
//      0                 .
//
// A face of this convex, origin-centred solid faces out exactly when dot(area vector, centroid) > 0.
// The guard lets a move turn a reversed face upright (the earlier fold guard refused any move that turned
// a face over), so the relaxation untangles the fold, and it keeps upright faces upright afterwards.
TEST(Enhance, RepairsFacesFoldedIntoTheSurface) {
  const TriangleSoup input = verify::icosahedron();
  const auto facing_in = [](const TriangleSoup& soup) {
    std::size_t count = 0;
    for (const Triangle& t : soup.triangles) {
      const std::array<Vec3, 3> p{soup.positions[t[0]], soup.positions[t[1]], soup.positions[t[2]]};
      if (!(dot(numeric::area_vector(p[0], p[1], p[2]), (p[0] + p[1]) + p[2]) > 0.0)) ++count;
    }
    return count;
  };
  const auto has = [](const Triangle& t, VertexIndex v) { return std::find(t.begin(), t.end(), v) != t.end(); };
  std::set<VertexIndex> ring;
  for (const Triangle& t : input.triangles) {
    if (has(t, 0)) ring.insert(t.begin(), t.end());
  }
  ring.erase(0);
  const VertexIndex w = *ring.begin();
  const auto beyond = std::find_if(input.triangles.begin(), input.triangles.end(),
                                   [&](const Triangle& t) { return has(t, w) && !has(t, 0); });
  ASSERT_NE(beyond, input.triangles.end());
  TriangleSoup folded = input;
  folded.positions[0] = ((input.positions[(*beyond)[0]] + input.positions[(*beyond)[1]]) + input.positions[(*beyond)[2]]) / 3.0;
  ASSERT_TRUE(validate(folded).valid);
  ASSERT_GT(facing_in(folded), 0U);

  Mesh mesh = to_openmesh(folded);
  EnhanceOptions fast;
  fast.speed = 1.0;
  fast.iterations = 5;
  const EnhanceResult result = enhance(mesh, InputSurface(input, -1.5), fast);
  const TriangleSoup after = to_soup(mesh);
  EXPECT_EQ(result.fixed_vertices, 0U);
  EXPECT_TRUE(validate(after).valid);
  EXPECT_EQ(facing_in(after), 0U);
  for (const Vec3& p : after.positions) EXPECT_LE(distance_to_surface(p, input), 1e-12);
}

// The fold's two faces point more than 90 degrees apart, so rule 4 refuses to flip their edge and only
// the repair flip may; with speed 0 and no length pass (whose collapses move vertices) no vertex moves,
// so nothing else can take the fold out.
TEST(Enhance, RepairFlipTakesOutAFoldThatTheShapeRulesRefuse) {
  const verify::FoldedQuad folded = verify::folded_quad();
  ASSERT_TRUE(validate(folded.input).valid);
  ASSERT_TRUE(validate(folded.mesh).valid);
  ASSERT_EQ(verify::inverted_faces_by_brute_force(folded.input, folded.input), 0U);
  ASSERT_EQ(verify::inverted_faces_by_brute_force(folded.mesh, folded.input), 1U);
  const auto unit_normal_of = [&](const Triangle& t) {
    return numeric::unit_normal(folded.mesh.positions[t[0]], folded.mesh.positions[t[1]], folded.mesh.positions[t[2]]);
  };
  const auto differs = [&](const Triangle& t) {
    return std::find(folded.input.triangles.begin(), folded.input.triangles.end(), t) == folded.input.triangles.end();
  };
  std::vector<Triangle> fold;
  std::copy_if(folded.mesh.triangles.begin(), folded.mesh.triangles.end(), std::back_inserter(fold), differs);
  ASSERT_EQ(fold.size(), 2U);
  EnhanceOptions still;
  ASSERT_LT(dot(unit_normal_of(fold[0]), unit_normal_of(fold[1])), still.flip_flatness);
  still.speed = 0.0;
  still.slide_speed = 0.0;
  still.iterations = 1;
  still.equalise_lengths = false;

  Mesh mesh = to_openmesh(folded.mesh);
  const EnhanceResult result = enhance(mesh, InputSurface(folded.input, -1.5), still);
  const TriangleSoup after = to_soup(mesh);
  EXPECT_EQ(result.repair_flips, 1U);
  EXPECT_GE(result.flips, result.repair_flips);
  EXPECT_TRUE(validate(after).valid);
  EXPECT_EQ(verify::inverted_faces_by_brute_force(after, folded.input), 0U);
  // A flip took the fold out, not a move.
  ASSERT_EQ(after.positions.size(), folded.input.positions.size());
  for (std::size_t v = 0; v < after.positions.size(); ++v) {
    EXPECT_LE(norm(after.positions[v] - folded.input.positions[v]), 1e-12) << "vertex " << v;
  }
}

//! The unit normals (canonical corners) of a standing cap's faces (x, y, o1), the cap, and (y, x, o2), the
//! other face, and of the two a flip of (x, y) makes, (o2, y, o1) and (o1, x, o2).
struct CapNormals {
  Vec3 cap, other, first, second;
};

CapNormals cap_normals(const verify::StandingCap& c) {
  const auto normal = [&](Triangle t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    const std::vector<Vec3>& p = c.mesh.positions;
    return numeric::unit_normal(p[t[0]], p[t[1]], p[t[2]]);
  };
  return {normal({c.x, c.y, c.o1}), normal({c.y, c.x, c.o2}), normal({c.o2, c.y, c.o1}), normal({c.o1, c.x, c.o2})};
}

//! The corners of `soup`'s faces at which they are caps (ALGORITHM.md 0.3).
std::size_t cap_corners(const TriangleSoup& soup) {
  std::size_t count = 0;
  for (const Triangle& t : soup.triangles) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::vector<Vec3>& p = soup.positions;
      count += numeric::is_cap(p[t[k]], p[t[(k + 1) % 3]], p[t[(k + 2) % 3]]) ? 1U : 0U;
    }
  }
  return count;
}

bool has_edge(const TriangleSoup& soup, VertexIndex a, VertexIndex b) {
  return std::any_of(soup.triangles.begin(), soup.triangles.end(), [&](const Triangle& t) {
    for (std::size_t k = 0; k < 3; ++k) {
      if (t[k] == a && t[(k + 1) % 3] == b) return true;
    }
    return false;
  });
}

//! One flip pass alone, at the flatness standing_cap was measured against: with speed 0 and no length
//! pass no vertex moves (each is on its own input surface), and only the last pass follows.
EnhanceOptions flip_pass_only() {
  EnhanceOptions options;
  options.speed = 0.0;
  options.slide_speed = 0.0;
  options.iterations = 1;
  options.equalise_lengths = false;
  options.flip_flatness = verify::kStandingCapFlatness;
  return options;
}

// verify/support/standing_cap: the cap stands 110 degrees out of the plane of the face across its edge, so
// rule 4 (which wants the two old faces flat to each other) refuses the edge, while the two faces its flip
// makes lie close to that other face; nothing else in the split icosahedron may flip (its faces are nearly
// equilateral, its valence-5 vertices apart). Only the cap flip takes the cap out.
TEST(Enhance, CapFlipTakesOutACapThatRuleFourRefuses) {
  const verify::StandingCap standing = verify::standing_cap(false);
  const TriangleSoup& shape = standing.mesh;
  ASSERT_TRUE(validate(shape).valid);
  ASSERT_TRUE(is_567(shape));
  ASSERT_EQ(cap_corners(shape), 1U);
  ASSERT_TRUE(numeric::is_cap(shape.positions[standing.o1], shape.positions[standing.x], shape.positions[standing.y]));
  const EnhanceOptions options = flip_pass_only();
  const CapNormals n = cap_normals(standing);
  ASSERT_LT(dot(n.cap, n.other), options.flip_flatness);
  ASSERT_GE(dot(n.first, n.second), options.flip_flatness);
  ASSERT_GE(dot(n.first, n.other), options.flip_flatness);
  ASSERT_GE(dot(n.second, n.other), options.flip_flatness);

  Mesh mesh = to_openmesh(shape);
  const EnhanceResult result = enhance(mesh, InputSurface(shape, -1.5), options);
  const TriangleSoup after = to_soup(mesh);
  EXPECT_EQ(result.flips, 1U);
  EXPECT_EQ(result.cap_flips, 1U);
  EXPECT_EQ(result.repair_flips, 0U);
  EXPECT_TRUE(validate(after).valid);
  EXPECT_TRUE(is_567(after));
  EXPECT_EQ(after.positions, shape.positions);
  EXPECT_FALSE(has_edge(after, standing.x, standing.y));
  EXPECT_TRUE(has_edge(after, standing.o1, standing.o2));
  EXPECT_EQ(cap_corners(after), 0U);
}

// The same cap with o2 moved towards (x, y) in its face's plane (135 degrees at o2: no cap): the faces the
// flip would make are still flat to each other, but steeper than the flatness allows against (y, x, o2),
// the face that is not a cap, so the cap flip refuses, and the mesh stays as it is.
TEST(Enhance, CapFlipRefusesFacesSteepAgainstTheFaceThatIsNotACap) {
  const verify::StandingCap standing = verify::standing_cap(true);
  const TriangleSoup& shape = standing.mesh;
  ASSERT_TRUE(validate(shape).valid);
  ASSERT_EQ(cap_corners(shape), 1U);
  ASSERT_TRUE(numeric::is_cap(shape.positions[standing.o1], shape.positions[standing.x], shape.positions[standing.y]));
  const EnhanceOptions options = flip_pass_only();
  const CapNormals n = cap_normals(standing);
  ASSERT_LT(dot(n.cap, n.other), options.flip_flatness);
  ASSERT_GE(dot(n.first, n.second), options.flip_flatness);
  ASSERT_LT(std::min(dot(n.first, n.other), dot(n.second, n.other)), options.flip_flatness);

  Mesh mesh = to_openmesh(shape);
  const TriangleSoup before = to_soup(mesh);
  const EnhanceResult result = enhance(mesh, InputSurface(shape, -1.5), options);
  EXPECT_EQ(result.flips, 0U);
  EXPECT_EQ(result.cap_flips, 0U);
  EXPECT_EQ(to_soup(mesh), before);
}

//! verify/support/cones.hpp's lopsided cone at its rigidity, enhanced by `iterations` at `speed` without the
//! length pass; returns the apex's position afterwards.
Vec3 enhanced_lopsided_apex(const verify::LopsidedCone& cone, double rigidity, double speed, int iterations,
                            EnhanceResult* result = nullptr) {
  Mesh mesh = to_openmesh(cone.mesh);
  EnhanceOptions options;
  options.speed = speed;
  options.iterations = iterations;
  options.equalise_lengths = false;
  const EnhanceResult report = enhance(mesh, InputSurface(cone.input, rigidity), options);
  EXPECT_TRUE(validate(to_soup(mesh)).valid);
  if (result != nullptr) *result = report;
  return to_vec3(mesh.point(Mesh::VertexHandle(0)));
}

// The lopsided cone's apex A, a tip with no crease edge (verify/support/cones.hpp), has its eight
// neighbours on a circle around a point 0.25 from it towards the middle of side (A, b0, b1), so relaxation
// pulls it down that side. Its reach is 0.25 L = 0.162 (L = 0.647 over the mesh's 32 faces). At speed 0.5
// one iteration's proposal is about 0.12 away: A takes it, stays on the input and within its reach.
TEST(Enhance, TipMovesTowardsItsNeighboursWithinItsReach) {
  const verify::LopsidedCone cone = verify::lopsided_cone(0.25);
  ASSERT_TRUE(validate(cone.input).valid);
  ASSERT_TRUE(validate(cone.mesh).valid);
  const BruteForceCreases classes = verify::brute_force_creases(cone.input, cone.kRigidity);
  ASSERT_TRUE(classes.tip(0));
  const double reach = 0.25 * target_edge_by_the_formula(cone.input, cone.mesh.triangles.size());
  ASSERT_NEAR(reach, 0.162, 0.001);
  EnhanceResult result;
  const Vec3 apex = enhanced_lopsided_apex(cone, cone.kRigidity, 0.5, 1, &result);
  EXPECT_EQ(result.tip_vertices, 1U);
  EXPECT_EQ(result.sliding_vertices, 8U);
  EXPECT_EQ(result.fixed_vertices, 0U);
  const Vec3 moved = apex - cone.input.positions[0];
  EXPECT_GT(norm(moved), 0.5 * reach);
  EXPECT_TRUE(within_reach_of_tip(apex, cone.input, 0, cone.mesh.triangles.size()));
  EXPECT_GT(dot(moved, Vec3{std::cos(std::numbers::pi / 8), std::sin(std::numbers::pi / 8), 0.0}), 0.0);
  EXPECT_LE(distance_to_surface(apex, cone.input), 1e-12);
}

// The same apex at speed 1: one iteration's proposal is about 0.24 away, farther than the reach (0.162)
// and nearer than twice it. As a vertex that is no feature (rigidity -1.5: none is) A takes it; as a tip
// its reach refuses it, and the projection of where A is, A itself, is what it takes. Over 15 iterations
// the neighbours spread around it and A moves in shorter steps, ending within its reach.
TEST(Enhance, TipReachRefusesALongerMove) {
  const verify::LopsidedCone cone = verify::lopsided_cone(0.25);
  const Vec3& input_apex = cone.input.positions[0];
  const double reach = 0.25 * target_edge_by_the_formula(cone.input, cone.mesh.triangles.size());
  const Vec3 free_apex = enhanced_lopsided_apex(cone, -1.5, 1.0, 1);
  ASSERT_GT(norm(free_apex - input_apex), reach);
  ASSERT_LT(norm(free_apex - input_apex), 2.0 * reach);
  EXPECT_LE(distance_to_surface(free_apex, cone.input), 1e-12);
  EXPECT_EQ(enhanced_lopsided_apex(cone, cone.kRigidity, 1.0, 1), input_apex);

  const Vec3 apex = enhanced_lopsided_apex(cone, cone.kRigidity, 1.0, EnhanceOptions{}.iterations);
  EXPECT_NE(apex, input_apex);
  EXPECT_TRUE(within_reach_of_tip(apex, cone.input, 0, cone.mesh.triangles.size()));
  EXPECT_LE(distance_to_surface(apex, cone.input), 1e-12);
  std::printf("lopsided cone's apex: %.4f from its input position after one iteration as a free vertex, %.4f as "
              "a tip after %d (reach %.4f)\n",
              norm(free_apex - input_apex), norm(apex - input_apex), EnhanceOptions{}.iterations, reach);
}

TEST(Enhance, UnreferencedInputVertexIsNeverACorrespondence) {
  // A stray input vertex right next to the mesh vertex must not capture it: it has no triangles.
  TriangleSoup input = verify::icosahedron();
  const Vec3 stray = input.positions[3] * 1.5;
  input.positions.push_back(stray);
  TriangleSoup shape = verify::icosahedron();
  shape.positions[3] = stray;
  Mesh mesh = to_openmesh(shape);
  enhance(mesh, InputSurface(input, 0.15));
  EXPECT_LE(distance_to_surface(to_vec3(mesh.point(Mesh::VertexHandle(3))), input), 1e-12);
}

TEST(Enhance, RejectsAFeatureVertexThatMoved) {
  const TriangleSoup input = verify::tetrahedron();
  Mesh mesh = to_openmesh(input);
  mesh.set_point(Mesh::VertexHandle(2), mesh.point(Mesh::VertexHandle(2)) * 1.01);
  EXPECT_THROW(enhance(mesh, InputSurface(input, 0.15)), std::invalid_argument);
}

TEST(Enhance, RejectsNegativeIterations) {
  Mesh mesh = to_openmesh(verify::icosahedron());
  EnhanceOptions options;
  options.iterations = -1;
  EXPECT_THROW(enhance(mesh, InputSurface(verify::icosahedron(), 0.15), options), std::invalid_argument);
}

TEST(Enhance, ZeroIterationsChangeNothing) {
  const TriangleSoup input = verify::ellipsoid(6);
  Mesh mesh = to_openmesh(input);
  mesh.set_point(Mesh::VertexHandle(7), mesh.point(Mesh::VertexHandle(7)) * 1.1);
  const TriangleSoup before = to_soup(mesh);
  EnhanceOptions options;
  options.iterations = 0;
  enhance(mesh, InputSurface(input, 0.15), options);
  EXPECT_EQ(to_soup(mesh), before);
}

// The box [0, 2] x [0, 1] x [0, 1] with one column of vertices at x = 0.5, unequally spaced along the four
// long edges (0.5 from one corner, 1.5 from the other), seen from +z (the four x = 0.5 vertices are the
// crease vertices c, one on each long edge, the eight corners have three crease edges each):
//
//   y = 1  o----c-----------o
//          |   /|          /|
//          |  / |       /   |      each quad split by its diagonal from its first corner
//          | /  |    /      |
//   y = 0  o----c-----------o
//         x=0  0.5          2
TriangleSoup unequal_box() { return verify::sharp_box({0.0, 0.5, 2.0}, {0.0, 1.0}, {0.0, 1.0}); }

TEST(CreaseVertices, BoxEdgeVertexHasTheCornersOfItsEdgeAsEnds) {
  const TriangleSoup box = unequal_box();
  ASSERT_TRUE(validate(box).valid);
  const Creases crease = crease_vertices(box, 0.15);
  ASSERT_EQ(crease.size(), 12U);
  for (VertexIndex v = 0; v < 12; ++v) {
    const Vec3& p = box.positions[v];
    if (p.x != 0.5) {
      EXPECT_FALSE(crease[v]) << "corner " << v;
      continue;
    }
    ASSERT_TRUE(crease[v]) << "edge vertex " << v;
    // Its ends are the two corners of its edge: same y and z, x = 0 and x = 2, in ascending index.
    const Vec3& first = box.positions[(*crease[v])[0]];
    const Vec3& second = box.positions[(*crease[v])[1]];
    EXPECT_LT((*crease[v])[0], (*crease[v])[1]);
    EXPECT_EQ(first, (Vec3{0.0, p.y, p.z}));
    EXPECT_EQ(second, (Vec3{2.0, p.y, p.z}));
  }
  EXPECT_EQ(crease, verify::brute_force_creases(box, 0.15).creases());
}

TEST(CreaseVertices, NoneWhereNoVertexHasExactlyTwoCreaseEdges) {
  // Every corner of the tetrahedron has three crease edges; the octahedron's faces meet at dot 1/3, so at
  // rigidity 0.15 it has no crease edge, at 0.5 four at every vertex; the ellipsoid has none.
  for (const auto& [name, soup, rigidity] :
       std::vector<std::tuple<std::string, TriangleSoup, double>>{{"tetrahedron", verify::tetrahedron(), 0.15},
                                                                 {"octahedron", verify::octahedron(), 0.15},
                                                                 {"octahedron", verify::octahedron(), 0.5},
                                                                 {"ellipsoid", verify::ellipsoid(12), 0.15}}) {
    const Creases crease = crease_vertices(soup, rigidity);
    EXPECT_EQ(std::count(crease.begin(), crease.end(), std::nullopt), static_cast<long>(soup.positions.size()))
        << name << " at " << rigidity;
  }
}

TEST(SlideProposal, NearestPointOfEitherSegmentToTheStep) {
  // Box vertex v at (0.5, 0, 0), crease ends (0, 0, 0) and (2, 0, 0), at its input position; its ring is
  // one extra vertex, so that the centroid is that vertex's position. Values chosen to be exact in binary.
  const TriangleSoup box = unequal_box();
  const numeric::SurfaceStars stars(box);
  VertexIndex v = 0;
  while (box.positions[v] != Vec3{0.5, 0.0, 0.0}) ++v;
  const CreaseEnds ends = *crease_vertices(box, 0.15)[v];
  std::vector<Vec3> start = box.positions;
  // Centroid (2, 0.5, 0.5): the step at speed 0.5 reaches (1.25, 0.25, 0.25), whose nearest point of the
  // domain is (1.25, 0, 0) on the segment to (2, 0, 0) (the other segment's nearest point is v).
  start.push_back({2.0, 0.5, 0.5});
  std::vector<VertexIndex> ring{static_cast<VertexIndex>(start.size() - 1)};
  EXPECT_EQ(slide_proposal(ring, start, v, v, ends, stars, 0.5), (Vec3{1.25, 0.0, 0.0}));
  // A centroid behind the far end clamps to it: the domain ends at the input neighbours.
  start.back() = {9.0, 0.0, 0.0};
  EXPECT_EQ(slide_proposal(ring, start, v, v, ends, stars, 1.0), (Vec3{2.0, 0.0, 0.0}));
  start.back() = {-9.0, 3.0, 0.0};
  EXPECT_EQ(slide_proposal(ring, start, v, v, ends, stars, 1.0), (Vec3{0.0, 0.0, 0.0}));
  // Straight across the crease: both segments give the vertex itself.
  start.back() = {0.5, 4.0, -3.0};
  EXPECT_EQ(slide_proposal(ring, start, v, v, ends, stars, 0.5), (Vec3{0.5, 0.0, 0.0}));
  // A tie between two different points goes to the segment to the smaller end: with the box corners
  // (0, 0, 1) and (0, 1, 0) as ends (vertices 1 and 2, mirror images of each other about v's plane
  // y = z), the step to (0, 1, 1) is at squared distance 1 from both.
  ASSERT_EQ(box.positions[1], (Vec3{0.0, 0.0, 1.0}));
  ASSERT_EQ(box.positions[2], (Vec3{0.0, 1.0, 0.0}));
  start.back() = {0.0, 1.0, 1.0};
  EXPECT_EQ(slide_proposal(ring, start, v, v, CreaseEnds{1, 2}, stars, 1.0), (Vec3{0.0, 0.0, 1.0}));
}

TEST(Enhance, CreaseVertexMovesTowardEqualSpacingAlongItsEdgeAndCornersStay) {
  const TriangleSoup box = unequal_box();
  const InputSurface surface(box, 0.15);
  // A vertex whose ring has as many neighbours at x = 0 as its quads' diagonals give it at x = 2 has its
  // centroid at x = 0.5 and waits for its neighbours on the other long edges to move first; after ten
  // iterations all four have moved.
  std::vector<double> previous_x(12, 0.5);
  for (int iterations = 1; iterations <= 10; ++iterations) {
    SCOPED_TRACE(iterations);
    Mesh mesh = to_openmesh(box);
    EnhanceOptions options;
    options.iterations = iterations;
    const EnhanceResult result = enhance(mesh, surface, options);
    EXPECT_EQ(result.fixed_vertices, 8U);
    EXPECT_EQ(result.sliding_vertices, 4U);
    EXPECT_EQ(result.tip_vertices, 0U);
    const TriangleSoup after = to_soup(mesh);
    EXPECT_TRUE(validate(after).valid);
    for (std::size_t v = 0; v < 12; ++v) {
      const Vec3& before = box.positions[v];
      const Vec3& now = after.positions[v];
      if (before.x != 0.5) {
        EXPECT_EQ(now, before) << "corner " << v;
        continue;
      }
      // On its edge bit for bit (the segment's direction has no y or z), moving toward the edge's
      // midpoint x = 1 in every iteration (x from 0.5 to 0.60..0.99 in ten), never past 1.5.
      EXPECT_EQ(now.y, before.y) << v;
      EXPECT_EQ(now.z, before.z) << v;
      EXPECT_GE(now.x, previous_x[v]) << v;
      EXPECT_LT(now.x, 1.5) << v;
      if (iterations == 10) {
        EXPECT_GT(now.x, 0.6) << v;
      }
      previous_x[v] = now.x;
    }
  }
}

RC_GTEST_PROP(Enhance, CreaseVerticesOfABoxStayOnTheirEdges, ()) {
  // Enhancement alone over the box itself, at any speeds: the corners stay, every edge vertex that stays
  // keeps the two coordinates of its edge bit for bit and stays between its crease ends, and the faces
  // stay valid. The length pass may collapse and split the sides' inner vertices and collapse edge
  // vertices into their neighbours along the edge (5.5.0), so vertices are found by handle.
  const TriangleSoup box = *verify::sharp_box();
  const Creases crease = crease_vertices(box, 0.15);
  EnhanceOptions options;
  options.iterations = *rc::gen::inRange(1, 12);
  options.speed = *rc::gen::element(0.1, 0.5, 1.0);
  options.slide_speed = *rc::gen::element(0.1, 0.25, 0.5, 1.0);
  Mesh mesh = to_openmesh(box);
  const MeshState before = state_of(mesh);
  const EnhanceResult result = enhance(mesh, InputSurface(box, 0.15), options);
  const MeshState after = state_of(mesh);
  RC_ASSERT(validate(after.soup).valid);
  const std::vector<bool> feature = feature_vertices(box, 0.15);
  std::size_t creases_removed = 0;
  RC_ASSERT(check_enhanced(before, after, box, verify::brute_force_creases(box, 0.15), result, &creases_removed) == 0U);
  std::size_t moved = 0;
  for (std::size_t v = 0; v < box.positions.size(); ++v) {
    if (!feature[v]) continue;
    const Mesh::VertexHandle handle(static_cast<int>(v));
    if (mesh.status(handle).deleted()) {
      RC_ASSERT(crease[v].has_value());  // a corner never goes
      continue;
    }
    const Vec3 p = to_vec3(mesh.point(handle));
    if (!crease[v]) {
      RC_ASSERT(p == box.positions[v]);
      continue;
    }
    const Vec3& a = box.positions[(*crease[v])[0]];
    const Vec3& b = box.positions[(*crease[v])[1]];
    const std::array<double, 3> pa{a.x, a.y, a.z}, pb{b.x, b.y, b.z}, pp{p.x, p.y, p.z};
    // (An end may be reached once the vertex there has slid away itself.)
    for (std::size_t k = 0; k < 3; ++k) {
      if (pa[k] == pb[k]) {
        RC_ASSERT(pp[k] == pa[k]);
      } else {
        RC_ASSERT(pp[k] >= std::min(pa[k], pb[k]));
        RC_ASSERT(pp[k] <= std::max(pa[k], pb[k]));
      }
    }
    moved += p != box.positions[v] ? 1U : 0U;
  }
  RC_ASSERT(result.sliding_vertices == static_cast<std::size_t>(
                                           std::count_if(crease.begin(), crease.end(), [](const auto& c) { return c; })));
  RC_CLASSIFY(moved > 0, "a crease vertex moved");
  RC_CLASSIFY(creases_removed > 0, "a crease vertex was collapsed");
  RC_CLASSIFY(result.collapses > 0, "collapsed a short edge");
  RC_CLASSIFY(result.splits > 0, "split a long edge");
}

RC_GTEST_PROP(Enhance, WholePipelineOnSharpBoxesStaysValid, ()) {
  const EnhanceResult result = check_pipeline(*verify::sharp_box());
  RC_CLASSIFY(result.rejected_moves > 0, "guard refused a move");
}

//! The standard deviation of the edge lengths of a closed soup over their mean, each edge once.
double edge_length_variation(const TriangleSoup& soup) {
  std::vector<double> lengths;
  for (const Triangle& t : soup.triangles) {
    for (std::size_t k = 0; k < 3; ++k) {
      // Each edge of a closed oriented manifold runs one way in one face and the other way in the other.
      if (t[k] < t[(k + 1) % 3]) lengths.push_back(norm(soup.positions[t[(k + 1) % 3]] - soup.positions[t[k]]));
    }
  }
  double sum = 0.0;
  for (const double l : lengths) sum += l;
  const double mean = sum / static_cast<double>(lengths.size());
  double squares = 0.0;
  for (const double l : lengths) squares += (l - mean) * (l - mean);
  return std::sqrt(squares / static_cast<double>(lengths.size())) / mean;
}

// What the length pass is for (ALGORITHM.md 5.5.0): decimation leaves edge lengths uneven, and flips and
// moves alone do not take vertices from dense regions to sparse ones. On the pipeline's way (conversion,
// decimation to the input's face count with the features pinned) over the bundled sample, the default
// enhancement both collapses and splits, and ends with edge lengths that vary measurably less than
// without the pass.
TEST(Enhance, LengthPassEvensOutEdgeLengths) {
  const TriangleSoup input = read_mesh(std::string(MESH567_SOURCE_DIR) + "/app/sample/eight.off").soup;
  ASSERT_TRUE(validate(input).valid);
  const InputSurface surface(input, 0.15);
  Mesh mesh = decimated_for_enhancement(input, surface);
  const double decimated = edge_length_variation(to_soup(mesh));

  Mesh without = mesh;
  EnhanceOptions off;
  off.equalise_lengths = false;
  const EnhanceResult plain = enhance(without, surface, off);
  EXPECT_EQ(plain.collapses + plain.splits, 0U);
  const EnhanceResult result = enhance(mesh, surface, {});
  EXPECT_GT(result.collapses, 0U);
  EXPECT_GT(result.splits, 0U);
  const double with_pass = edge_length_variation(to_soup(mesh));
  const double without_pass = edge_length_variation(to_soup(without));
  std::printf("edge length variation: %.4f decimated, %.4f enhanced without the length pass, %.4f with it "
              "(%zu collapses, %zu splits)\n",
              decimated, without_pass, with_pass, result.collapses, result.splits);
  EXPECT_LT(with_pass, 0.75 * without_pass);
}

TEST(Enhance, FineMeshOverCoarseSurfaceIsFast) {
  // 200K vertices near (not on) a 4K-vertex ellipsoid: the first correspondences come from the grid.
  const TriangleSoup input = verify::ellipsoid(32);
  TriangleSoup fine = verify::ellipsoid(224);
  for (Vec3& p : fine.positions) p = p * 1.01;
  Mesh mesh = to_openmesh(fine);
  const auto start = std::chrono::steady_clock::now();
  const EnhanceResult result = enhance(mesh, InputSurface(input, 0.15), {});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const TriangleSoup after = to_soup(mesh);
  std::printf("enhanced %zu vertices in %.2f s\n", after.positions.size(), seconds);
  EXPECT_EQ(result.iterations, static_cast<std::size_t>(EnhanceOptions{}.iterations));
  // Spot-check the surface condition by brute force on every 997th live vertex (the length pass
  // deletes some).
  const double tolerance = 1e-9 * bounding_box_diagonal(input);
  for (std::size_t i = 0; i < after.positions.size(); i += 997) {
    EXPECT_LE(distance_to_surface(after.positions[i], input), tolerance);
  }
}

}  // namespace
}  // namespace mesh567::reference
