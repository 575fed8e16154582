#include "reference/enhance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/canonical_triangle.hpp"
#include "core/crease_vertices.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/star_landing.hpp"
#include "core/numeric/surface_normals.hpp"
#include "core/numeric/surface_stars.hpp"
#include "core/phases/acceptance.hpp"
#include "core/phases/inversion_check.hpp"
#include "core/phases/length_rules.hpp"
#include "core/phases/relaxation.hpp"
#include "core/phases/valence_deviation.hpp"
#include "reference/length_pass.hpp"

namespace mesh567::reference {
namespace {

using VH = Mesh::VertexHandle;

Triangle corners(const Mesh& mesh, Mesh::FaceHandle f) {
  Triangle t{};
  std::size_t corner = 0;
  for (const VH w : mesh.fv_range(f)) t[corner++] = static_cast<VertexIndex>(w.idx());
  return canonical(t);
}

//! The largest largest_cosine (ALGORITHM.md 0.3) of the faces around v, with v at x and the others at
//! `current`: the cosine of the smallest angle in v's star.
double worst_cosine(const Mesh& mesh, VH v, const Vec3& x, const std::vector<Vec3>& current) {
  const VertexIndex moved = static_cast<VertexIndex>(v.idx());
  double worst = 0.0;
  for (const Mesh::FaceHandle f : mesh.vf_range(v)) {
    const Triangle t = corners(mesh, f);
    std::array<Vec3, 3> p{};
    for (std::size_t i = 0; i < 3; ++i) p[i] = t[i] == moved ? x : current[t[i]];
    worst = std::max(worst, numeric::largest_cosine(p[0], p[1], p[2]));
  }
  return worst;
}

//! The guard (ALGORITHM.md 5.5.2): every face around v, with v at x and correspondence k and its other
//! corners at `current` and `correspondence`, is not degenerate, is not inverted against the input unless
//! it was, and stays upright if it was.
bool is_safe(const Mesh& mesh, VH v, const Vec3& x, VertexIndex k, const std::vector<Vec3>& current,
             const std::vector<VertexIndex>& correspondence, const std::vector<Vec3>& normals,
             InversionCheck& inversion) {
  const VertexIndex moved = static_cast<VertexIndex>(v.idx());
  for (const Mesh::FaceHandle f : mesh.vf_range(v)) {
    const Triangle t = corners(mesh, f);
    std::array<Vec3, 3> after{};
    for (std::size_t i = 0; i < 3; ++i) after[i] = t[i] == moved ? x : current[t[i]];
    if (numeric::is_degenerate(after[0], after[1], after[2])) return false;
    std::array<VertexIndex, 3> hints{};
    for (std::size_t i = 0; i < 3; ++i) hints[i] = t[i] == moved ? k : correspondence[t[i]];
    if (inversion.inverted(after[0], after[1], after[2], hints) &&
        !inversion.inverted(current[t[0]], current[t[1]], current[t[2]],
                            {correspondence[t[0]], correspondence[t[1]], correspondence[t[2]]})) {
      return false;
    }
    const Vec3 direction_before =
        (normals[correspondence[t[0]]] + normals[correspondence[t[1]]]) + normals[correspondence[t[2]]];
    if (!numeric::faces_along(current[t[0]], current[t[1]], current[t[2]], direction_before)) continue;
    std::array<Vec3, 3> corner_normal{};
    for (std::size_t i = 0; i < 3; ++i) corner_normal[i] = normals[t[i] == moved ? k : correspondence[t[i]]];
    const Vec3 direction_after = (corner_normal[0] + corner_normal[1]) + corner_normal[2];
    if (!numeric::faces_along(after[0], after[1], after[2], direction_after)) return false;
  }
  return true;
}

//! The positions of t's corners, in t's order.
std::array<Vec3, 3> corners_at(const Mesh& mesh, const Triangle& t) {
  return {to_vec3(mesh.point(VH(static_cast<int>(t[0])))), to_vec3(mesh.point(VH(static_cast<int>(t[1])))),
          to_vec3(mesh.point(VH(static_cast<int>(t[2]))))};
}

//! Whether face t, canonical corners at their current positions, is inverted against the input
//! (ALGORITHM.md 5.4).
bool inverted(const Mesh& mesh, Triangle t, const std::vector<VertexIndex>& correspondence, InversionCheck& inversion) {
  t = canonical(t);
  const std::array<Vec3, 3> p = corners_at(mesh, t);
  return inversion.inverted(p[0], p[1], p[2], {correspondence[t[0]], correspondence[t[1]], correspondence[t[2]]});
}

//! Whether face t, canonical corners at their current positions, faces along the sum of its corners'
//! input normals (upright, ALGORITHM.md 5.4) and is not inverted against the input face nearest to it.
bool acceptable(const Mesh& mesh, Triangle t, const std::vector<VertexIndex>& correspondence,
                const std::vector<Vec3>& normals, InversionCheck& inversion) {
  t = canonical(t);
  const Vec3 direction =
      (normals[correspondence[t[0]]] + normals[correspondence[t[1]]]) + normals[correspondence[t[2]]];
  const std::array<Vec3, 3> p = corners_at(mesh, t);
  return numeric::faces_along(p[0], p[1], p[2], direction) && !inverted(mesh, t, correspondence, inversion);
}

struct FaceShape {
  Vec3 normal;
  double largest_cosine = 0.0;
  bool degenerate = false;
};

FaceShape shape(const Mesh& mesh, const Triangle& face) {
  const std::array<Vec3, 3> p = corners_at(mesh, canonical(face));
  return {numeric::unit_normal(p[0], p[1], p[2]), numeric::largest_cosine(p[0], p[1], p[2]),
          numeric::is_degenerate(p[0], p[1], p[2])};
}

enum class FlipVerdict { kRefused, kImproves, kRepairs, kCaps };

//! Whether face (apex, a, b) is a cap at its corner `apex` (ALGORITHM.md 0.3).
bool is_cap(const Mesh& mesh, VertexIndex apex, VertexIndex a, VertexIndex b) {
  const std::array<Vec3, 3> p = corners_at(mesh, {apex, a, b});
  return numeric::is_cap(p[0], p[1], p[2]);
}

//! ALGORITHM.md 5.5.1 rules 1-6, or the repair or cap flip's tests, for edge (x, y) with faces (x, y, o1) and
//! (y, x, o2); rule 6's regularity branch only when `regularise` (every pass but the last).
FlipVerdict judge_flip(const Mesh& mesh, VertexIndex x, VertexIndex y, VertexIndex o1, VertexIndex o2,
                       const std::vector<VertexIndex>& correspondence, const std::vector<Vec3>& normals,
                       InversionCheck& inversion, double flatness, bool regularise) {
  const auto valence = [&](VertexIndex v) { return mesh.valence(VH(static_cast<int>(v))); };
  if (valence(x) < 6 || valence(y) < 6 || valence(o1) > 6 || valence(o2) > 6) return FlipVerdict::kRefused;
  if (mesh.find_halfedge(VH(static_cast<int>(o1)), VH(static_cast<int>(o2))).is_valid()) return FlipVerdict::kRefused;
  const FaceShape f1 = shape(mesh, {x, y, o1});
  const FaceShape f2 = shape(mesh, {y, x, o2});
  const FaceShape g1 = shape(mesh, {o2, y, o1});
  const FaceShape g2 = shape(mesh, {o1, x, o2});
  if (g1.degenerate || g2.degenerate) return FlipVerdict::kRefused;
  const bool repair = inverted(mesh, {x, y, o1}, correspondence, inversion) ||
                      inverted(mesh, {y, x, o2}, correspondence, inversion);
  const bool cap1 = !repair && is_cap(mesh, o1, x, y);
  const bool cap2 = !repair && is_cap(mesh, o2, y, x);
  const auto flat = [&](const Vec3& m, const Vec3& n) { return dot(m, n) >= flatness; };
  if (repair) {
    if (!flat(g1.normal, g2.normal)) return FlipVerdict::kRefused;
  } else {
    if (cap1 != cap2) {
      // Rule 4 against the face that is not a cap only.
      const Vec3& n = cap1 ? f2.normal : f1.normal;
      if (!flat(g1.normal, g2.normal) || !flat(g1.normal, n) || !flat(g2.normal, n)) return FlipVerdict::kRefused;
    } else {
      if (!flat(f1.normal, f2.normal)) return FlipVerdict::kRefused;
      for (const FaceShape* g : {&g1, &g2}) {
        if (!flat(g->normal, f1.normal) || !flat(g->normal, f2.normal)) return FlipVerdict::kRefused;
      }
    }
    if (!(std::max(g1.largest_cosine, g2.largest_cosine) < std::max(f1.largest_cosine, f2.largest_cosine) ||
          (regularise && flip_lowers_valence_deviation(valence(x), valence(y), valence(o1), valence(o2))))) {
      return FlipVerdict::kRefused;
    }
  }
  if (!acceptable(mesh, {o2, y, o1}, correspondence, normals, inversion) ||
      !acceptable(mesh, {o1, x, o2}, correspondence, normals, inversion)) {
    return FlipVerdict::kRefused;
  }
  if (repair) return FlipVerdict::kRepairs;
  return cap1 != cap2 ? FlipVerdict::kCaps : FlipVerdict::kImproves;
}

//! One flip pass (ALGORITHM.md 5.5.1): the vertex pairs that are edges at its start, ascending by
//! (min, max); counts its flips, repair flips and cap flips in `result`. `regularise` is false for the last pass (5.5).
void flip_pass(Mesh& mesh, const std::vector<VertexIndex>& correspondence, const std::vector<Vec3>& normals,
               InversionCheck& inversion, double flatness, bool regularise, EnhanceResult& result) {
  std::vector<std::pair<VertexIndex, VertexIndex>> pairs;
  for (const Mesh::EdgeHandle e : mesh.edges()) {
    const auto a = static_cast<VertexIndex>(mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx());
    const auto b = static_cast<VertexIndex>(mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)).idx());
    pairs.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [a, b] : pairs) {
    if (mesh.valence(VH(static_cast<int>(a))) < 6 || mesh.valence(VH(static_cast<int>(b))) < 6) continue;
    const Mesh::HalfedgeHandle h = mesh.find_halfedge(VH(static_cast<int>(a)), VH(static_cast<int>(b)));
    if (!h.is_valid()) continue;
    const auto o1 = static_cast<VertexIndex>(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)).idx());
    const Mesh::HalfedgeHandle t = mesh.opposite_halfedge_handle(h);
    const auto o2 = static_cast<VertexIndex>(mesh.to_vertex_handle(mesh.next_halfedge_handle(t)).idx());
    const FlipVerdict verdict =
        judge_flip(mesh, a, b, o1, o2, correspondence, normals, inversion, flatness, regularise);
    if (verdict == FlipVerdict::kRefused) continue;
    mesh.flip(mesh.edge_handle(h));
    ++result.flips;
    if (verdict == FlipVerdict::kRepairs) ++result.repair_flips;
    if (verdict == FlipVerdict::kCaps) ++result.cap_flips;
  }
}

}  // namespace

EnhanceResult enhance(Mesh& mesh, const InputSurface& input_surface, const EnhanceOptions& options) {
  if (!std::isfinite(options.speed) || !std::isfinite(options.slide_speed) || !std::isfinite(options.flip_flatness) ||
      options.iterations < 0) {
    throw std::invalid_argument(
        "enhance: speed, slide_speed and flip_flatness must be finite and iterations non-negative");
  }
  const std::vector<bool>& input_feature = input_surface.features();
  const std::vector<std::optional<CreaseEnds>>& input_crease = input_surface.creases();
  const std::size_t slots = mesh.n_vertices();
  // A feature vertex stays (fixed), slides along its crease (crease) or moves within its reach (tip):
  // ALGORITHM.md 5.2.
  std::vector<bool> fixed(slots, false);
  std::vector<bool> tip(slots, false);
  std::vector<std::optional<CreaseEnds>> crease(slots);
  EnhanceResult result;
  for (const VH v : mesh.vertices()) {
    const std::size_t i = static_cast<std::size_t>(v.idx());
    if (i >= input_feature.size() || !input_feature[i]) continue;
    if (to_vec3(mesh.point(v)) != input_surface.positions()[i]) {
      throw std::invalid_argument("enhance: feature vertex " + std::to_string(i) +
                                  " is not at its input position (pin features during decimation)");
    }
    if (input_crease[i]) {
      crease[i] = input_crease[i];
      ++result.sliding_vertices;
    } else if (input_surface.tips()[i]) {
      tip[i] = true;
      ++result.tip_vertices;
    } else {
      fixed[i] = true;
      ++result.fixed_vertices;
    }
  }

  const numeric::SurfaceStars& stars = input_surface.stars();
  const std::vector<Vec3> normals = numeric::vertex_normals(stars);
  InversionCheck inversion(input_surface);
  std::vector<VertexIndex> correspondence(slots, 0);
  for (const VH v : mesh.vertices()) {
    const std::size_t i = static_cast<std::size_t>(v.idx());
    correspondence[i] = fixed[i] || crease[i] ? static_cast<VertexIndex>(i)
                                              : input_surface.nearest_corner(to_vec3(mesh.point(v)));
  }

  // Every proposal is computed from the positions and correspondences at the start of the iteration
  // (Jacobi), so the visit order only matters in the acceptance pass, which is by ascending index.
  std::vector<Vec3> start(slots);
  std::vector<Vec3> accepted(slots);
  std::vector<Vec3> proposed(slots);
  std::vector<VertexIndex> proposed_correspondence(slots, 0);
  std::vector<VertexIndex> ring;
  std::size_t live_faces = 0;
  for ([[maybe_unused]] const Mesh::FaceHandle f : mesh.faces()) ++live_faces;
  const LengthTargets targets = length_targets(input_surface.area(), live_faces);
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    if (options.equalise_lengths) {
      length_pass(mesh, input_surface, normals, inversion, targets, correspondence, live_faces, result);
      // A split's new vertex is neither fixed nor a crease vertex; length_pass gave it its correspondence.
      const std::size_t grown = mesh.n_vertices();
      fixed.resize(grown, false);
      tip.resize(grown, false);
      crease.resize(grown);
      start.resize(grown);
      proposed.resize(grown);
      proposed_correspondence.resize(grown, 0);
    }
    flip_pass(mesh, correspondence, normals, inversion, options.flip_flatness, true, result);
    for (const VH v : mesh.vertices()) start[static_cast<std::size_t>(v.idx())] = to_vec3(mesh.point(v));
    for (const VH v : mesh.vertices()) {
      const std::size_t i = static_cast<std::size_t>(v.idx());
      if (fixed[i]) continue;
      ring.clear();
      for (const VH w : mesh.vv_range(v)) ring.push_back(static_cast<VertexIndex>(w.idx()));
      if (crease[i]) {
        proposed[i] = slide_proposal(ring, start, static_cast<VertexIndex>(i), correspondence[i], *crease[i], stars,
                                     options.slide_speed);
        proposed_correspondence[i] = correspondence[i];
        continue;
      }
      const numeric::StarLanding landing = relaxation_proposal(ring, start, static_cast<VertexIndex>(i), correspondence[i],
                                                               normals[correspondence[i]], stars, options.speed);
      proposed[i] = landing.point;
      proposed_correspondence[i] = landing.corner;
    }

    accepted = start;
    for (const VH v : mesh.vertices()) {
      const std::size_t i = static_cast<std::size_t>(v.idx());
      if (fixed[i]) continue;
      const auto safe = [&](const Vec3& x, VertexIndex k) {
        if (tip[i] && !within_tip_reach(x, input_surface.positions()[i], targets.target)) return false;
        return is_safe(mesh, v, x, k, accepted, correspondence, normals, inversion);
      };
      const auto keeps_angles = [&](const Vec3& x) {
        return worst_cosine(mesh, v, x, accepted) <= worst_cosine(mesh, v, accepted[i], accepted);
      };
      const bool taken = crease[i] ? accept_slide(proposed[i], correspondence[i], accepted[i], safe, keeps_angles)
                                   : accept_move(stars, proposed[i], proposed_correspondence[i], accepted[i],
                                                 correspondence[i], safe, keeps_angles);
      if (!taken) ++result.rejected_moves;
    }
    for (const VH v : mesh.vertices()) {
      const std::size_t i = static_cast<std::size_t>(v.idx());
      if (!fixed[i]) mesh.set_point(v, to_point(accepted[i]));
    }
    ++result.iterations;
    if (options.on_progress) {
      options.on_progress({Stage::enhance, result.iterations, static_cast<std::size_t>(options.iterations), live_faces});
    }
  }
  if (options.iterations > 0) {
    flip_pass(mesh, correspondence, normals, inversion, options.flip_flatness, false, result);
  }
  return result;
}

}  // namespace mesh567::reference
