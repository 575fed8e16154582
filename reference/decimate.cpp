#include "reference/decimate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

#include "core/canonical_triangle.hpp"
#include "core/decimation_rules.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/quadric.hpp"
#include "core/numeric/surface_stars.hpp"
#include "core/validate.hpp"

namespace mesh567::reference {
namespace {

using numeric::Quadric;
using VH = Mesh::VertexHandle;
using EH = Mesh::EdgeHandle;
using HH = Mesh::HalfedgeHandle;
using FH = Mesh::FaceHandle;

std::size_t at(int idx) { return static_cast<std::size_t>(idx); }

std::array<VH, 3> canonical_corners(const Mesh& mesh, FH f) {
  std::array<VH, 3> c{VH(-1), VH(-1), VH(-1)};
  std::size_t i = 0;
  for (const VH v : mesh.fv_range(f)) c[i++] = v;
  return canonical(c);
}

std::array<VertexIndex, 3> sorted_triple(const std::array<VH, 3>& c) {
  std::array<VertexIndex, 3> t{static_cast<VertexIndex>(c[0].idx()), static_cast<VertexIndex>(c[1].idx()),
                               static_cast<VertexIndex>(c[2].idx())};
  std::sort(t.begin(), t.end());
  return t;
}

struct Placement {
  Vec3 position{};
  VertexIndex correspondence = 0;
  //! The larger endpoint survives the collapse: it is pinned and the placement is its position.
  bool keeps_b = false;
};

struct Evaluation {
  bool allowed = false;
  double cost = 0.0;
  Placement placement{};
};

// The queue key: cheapest first, then the smaller and the larger endpoint index.
using Key = std::tuple<double, int, int>;

//! Throws std::logic_error (prefixed by `where`) unless the mesh is a valid closed manifold (validate())
//! and every live vertex has valence 5..7.
void check_closed_567(const Mesh& mesh, const std::string& where) {
  const ValidationReport report = validate(to_soup(mesh));
  if (!report.valid) throw std::logic_error(where + report.problems.front());
  for (const VH v : mesh.vertices()) {
    const std::size_t valence = mesh.valence(v);
    if (valence < 5 || valence > 7) {
      throw std::logic_error(where + "vertex " + std::to_string(v.idx()) + " has valence " + std::to_string(valence));
    }
  }
}

class Decimator {
 public:
  Decimator(Mesh& mesh, const DecimateOptions& options, const numeric::SurfaceStars& surface)
      : mesh_(mesh), options_(options), surface_(surface) {
    quadrics_.resize(mesh_.n_vertices());
    correspondence_.resize(mesh_.n_vertices());
    for (const VH v : mesh_.vertices()) {
      quadrics_[at(v.idx())] = initial_quadric(v);
      correspondence_[at(v.idx())] = surface_.nearest_star_vertex(position(v));
    }
    keys_.assign(mesh_.n_edges(), Key{});
    queued_.assign(mesh_.n_edges(), false);
    for (const EH e : mesh_.edges()) refresh(e);
  }

  DecimateResult run() {
    const auto faces = static_cast<std::size_t>(std::distance(mesh_.faces().begin(), mesh_.faces().end()));
    return run_collapse_loop(
        faces, options_,
        [&] {
          if (queue_.empty()) return false;
          collapse_cheapest();
          return true;
        },
        [&] { return flip_pass(); });
  }

 private:
  Vec3 position(VH v) const { return to_vec3(mesh_.point(v)); }
  bool pinned(VH v) const {
    const std::size_t i = at(v.idx());
    return i < options_.pinned.size() && options_.pinned[i];
  }

  Quadric initial_quadric(VH v) const {
    std::vector<std::pair<std::array<VertexIndex, 3>, Quadric>> faces;
    for (const FH f : mesh_.vf_range(v)) {
      const auto c = canonical_corners(mesh_, f);
      faces.emplace_back(sorted_triple(c), numeric::face_quadric(position(c[0]), position(c[1]), position(c[2])));
    }
    std::sort(faces.begin(), faces.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
    Quadric sum;
    for (const auto& [triple, q] : faces) sum = sum + q;
    return sum;
  }

  //! The edge's endpoints, smaller index first.
  std::pair<VH, VH> endpoints(EH e) const {
    const HH h = mesh_.halfedge_handle(e, 0);
    VH a = mesh_.from_vertex_handle(h);
    VH b = mesh_.to_vertex_handle(h);
    if (b.idx() < a.idx()) std::swap(a, b);
    return {a, b};
  }
  VH opposite(HH h) const { return mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h)); }

  std::vector<VH> neighbours(VH v) const {
    std::vector<VH> n;
    for (const VH w : mesh_.vv_range(v)) n.push_back(w);
    return n;
  }

  //! The merged vertex's position and correspondence for collapsing (a, b), a < b, with quadric
  //! q = Q_a + Q_b: the quadric's target projected onto the surface (ALGORITHM.md 4.3).
  Placement placement(VH a, VH b, const Quadric& q) const {
    const Placement at_a{position(a), correspondence_[at(a.idx())], false};
    const Placement at_b{position(b), correspondence_[at(b.idx())], true};
    if (pinned(a) && pinned(b)) return slide_lands_on_b(q, at_a.position, at_b.position) ? at_b : at_a;
    if (pinned(a)) return at_a;
    if (pinned(b)) return at_b;
    const numeric::SurfaceStars::Landing landing = surface_.land(
        unprojected_target(q, position(a), position(b)), correspondence_[at(a.idx())], correspondence_[at(b.idx())]);
    return {landing.point, landing.correspondence};
  }

  //! Whether moving every face around a or b, except the two on edge (a, b), to have p in place of a and
  //! b keeps each face's normal on the same side and the face non-degenerate.
  bool geometry_ok(VH a, VH b, const Vec3& p) const {
    for (const VH centre : {a, b}) {
      for (const FH f : mesh_.vf_range(centre)) {
        const auto c = canonical_corners(mesh_, f);
        const bool has_a = c[0] == a || c[1] == a || c[2] == a;
        const bool has_b = c[0] == b || c[1] == b || c[2] == b;
        if (has_a && has_b) continue;
        std::array<Vec3, 3> before{};
        std::array<Vec3, 3> after{};
        for (std::size_t i = 0; i < 3; ++i) {
          before[i] = position(c[i]);
          after[i] = (c[i] == a || c[i] == b) ? p : before[i];
        }
        const Vec3 n0 = numeric::area_vector(before[0], before[1], before[2]);
        const Vec3 n1 = numeric::area_vector(after[0], after[1], after[2]);
        if (!(dot(n0, n1) > 0.0)) return false;
        if (numeric::is_degenerate(after[0], after[1], after[2])) return false;
      }
    }
    return true;
  }

  Evaluation evaluate(EH e) const {
    Evaluation result;
    const auto [a, b] = endpoints(e);
    const HH h = mesh_.find_halfedge(a, b);
    const VH u1 = opposite(h);
    const VH u2 = opposite(mesh_.opposite_halfedge_handle(h));
    const auto da = static_cast<unsigned>(mesh_.valence(a));
    const auto db = static_cast<unsigned>(mesh_.valence(b));
    const auto du1 = static_cast<unsigned>(mesh_.valence(u1));
    const auto du2 = static_cast<unsigned>(mesh_.valence(u2));
    if (!collapse_valences_allowed(da, db, du1, du2)) return result;
    // Link condition: u1 and u2 must be the only common neighbours, or the collapse pinches the surface.
    const std::vector<VH> na = neighbours(a);
    std::size_t common = 0;
    for (const VH w : mesh_.vv_range(b)) common += static_cast<std::size_t>(std::count(na.begin(), na.end(), w));
    if (common != 2) return result;
    const Quadric q = quadrics_[at(a.idx())] + quadrics_[at(b.idx())];
    if (pinned(a) && pinned(b) && !crease_slides(q, position(a), position(b), options_.slide_tolerance)) return result;
    const Placement at_a{position(a), correspondence_[at(a.idx())], false};
    const Placement at_b{position(b), correspondence_[at(b.idx())], false};
    // Named copies: clang 14 cannot capture structured bindings.
    const auto safe = [&, a = a, b = b](const Vec3& p) { return geometry_ok(a, b, p); };
    const std::optional<Placement> chosen = choose_placement(placement(a, b, q), at_a, at_b, pinned(a) || pinned(b), safe);
    if (!chosen) return result;
    result.allowed = true;
    result.placement = *chosen;
    result.cost = collapse_cost(q, result.placement.position, position(a), position(b), options_.length_weight,
                                regularity_factor(da, db, du1, du2, options_.regularity_weight));
    return result;
  }

  // The key is stored rather than recomputed because a flip or collapse changes an edge's endpoints
  // before its old key is erased.
  void dequeue(EH e) {
    if (!queued_[at(e.idx())]) return;
    queue_.erase(keys_[at(e.idx())]);
    queued_[at(e.idx())] = false;
  }

  void store(EH e, const Evaluation& evaluation) {
    dequeue(e);
    if (!evaluation.allowed) return;
    const auto [a, b] = endpoints(e);
    keys_[at(e.idx())] = {evaluation.cost, a.idx(), b.idx()};
    queued_[at(e.idx())] = true;
    queue_.insert(keys_[at(e.idx())]);
  }

  void refresh(EH e) { store(e, evaluate(e)); }

  //! Every edge with an endpoint in the closed neighbourhood of `centres`: for the survivor and opposite
  //! vertices of a collapse, or the quad of a flip, the only edges whose cost or admissibility can have
  //! changed (ALGORITHM.md 4.4).
  std::vector<EH> edges_near(const std::vector<VH>& centres) const {
    std::vector<VH> region = centres;
    for (const VH c : centres) {
      for (const VH w : mesh_.vv_range(c)) region.push_back(w);
    }
    std::vector<EH> edges;
    for (const VH v : region) {
      for (const EH e : mesh_.ve_range(v)) edges.push_back(e);
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
  }

  void collapse_cheapest() {
    const VH a(std::get<1>(*queue_.begin()));
    const VH b(std::get<2>(*queue_.begin()));
    const HH h = mesh_.find_halfedge(a, b);
    const VH u1 = opposite(h);
    const VH u2 = opposite(mesh_.opposite_halfedge_handle(h));
    const Evaluation evaluation = evaluate(mesh_.edge_handle(h));
    const VH survivor = evaluation.placement.keeps_b ? b : a;
    const VH removed = survivor == a ? b : a;
    for (const EH e : mesh_.ve_range(a)) dequeue(e);
    for (const EH e : mesh_.ve_range(b)) dequeue(e);
    quadrics_[at(survivor.idx())] = quadrics_[at(a.idx())] + quadrics_[at(b.idx())];
    mesh_.collapse(mesh_.find_halfedge(removed, survivor));
    mesh_.set_point(survivor, to_point(evaluation.placement.position));
    correspondence_[at(survivor.idx())] = evaluation.placement.correspondence;
    for (const EH e : edges_near({survivor, u1, u2})) refresh(e);
    if (options_.check_invariants) check("collapse");
  }

  //! Whether flipping edge h (x -> y, faces (x, y, o1) and (y, x, o2)) keeps every valence in 5..7,
  //! keeps the mesh manifold and passes the flatness test (ALGORITHM.md 4.5).
  bool flip_candidate(HH h) const {
    const HH t = mesh_.opposite_halfedge_handle(h);
    const VH x = mesh_.from_vertex_handle(h);
    const VH y = mesh_.to_vertex_handle(h);
    const VH o1 = opposite(h);
    const VH o2 = opposite(t);
    if (!flip_valences_allowed(mesh_.valence(x), mesh_.valence(y), mesh_.valence(o1), mesh_.valence(o2))) return false;
    if (mesh_.find_halfedge(o1, o2).is_valid()) return false;

    const Vec3 n1 = face_normal(mesh_.face_handle(h));
    const Vec3 n2 = face_normal(mesh_.face_handle(t));
    const std::array<VH, 3> new1 = canonical(std::array<VH, 3>{o2, y, o1});
    const std::array<VH, 3> new2 = canonical(std::array<VH, 3>{o1, x, o2});
    if (numeric::is_degenerate(position(new1[0]), position(new1[1]), position(new1[2])) ||
        numeric::is_degenerate(position(new2[0]), position(new2[1]), position(new2[2]))) {
      return false;
    }
    std::vector<Vec3> around{n1, n2, numeric::unit_normal(position(new1[0]), position(new1[1]), position(new1[2])),
                             numeric::unit_normal(position(new2[0]), position(new2[1]), position(new2[2]))};
    for (const HH side : {mesh_.next_halfedge_handle(h), mesh_.prev_halfedge_handle(h),
                          mesh_.next_halfedge_handle(t), mesh_.prev_halfedge_handle(t)}) {
      around.push_back(face_normal(mesh_.face_handle(mesh_.opposite_halfedge_handle(side))));
    }
    return flat_enough(around, n1, n2, options_.flip_flatness);
  }

  Vec3 face_normal(FH f) const {
    const auto c = canonical_corners(mesh_, f);
    return numeric::unit_normal(position(c[0]), position(c[1]), position(c[2]));
  }

  //! Flips e when the flip passes flip_candidate and strictly raises the number of allowed collapses.
  bool try_flip(EH e) {
    const HH h = mesh_.halfedge_handle(e, 0);
    if (!flip_candidate(h)) return false;
    const std::vector<VH> quad{mesh_.from_vertex_handle(h), mesh_.to_vertex_handle(h), opposite(h),
                               opposite(mesh_.opposite_halfedge_handle(h))};
    // The closed neighbourhood of the quad is the same vertex set before and after the flip, and no edge
    // outside it changes admissibility, so comparing counts there compares the whole mesh's counts.
    std::size_t before = 0;
    for (const EH near : edges_near(quad)) before += queued_[at(near.idx())] ? 1U : 0U;
    mesh_.flip(e);
    const std::vector<EH> near_after = edges_near(quad);
    std::vector<Evaluation> evaluations;
    std::size_t after = 0;
    for (const EH near : near_after) {
      evaluations.push_back(evaluate(near));
      after += evaluations.back().allowed ? 1U : 0U;
    }
    if (after <= before) {
      mesh_.flip(e);
      return false;
    }
    for (std::size_t i = 0; i < near_after.size(); ++i) store(near_after[i], evaluations[i]);
    if (options_.check_invariants) check("flip");
    return true;
  }

  std::size_t flip_pass() {
    std::vector<std::pair<VH, VH>> order;
    for (const EH e : mesh_.edges()) order.push_back(endpoints(e));
    std::sort(order.begin(), order.end());
    std::size_t flipped = 0;
    for (const auto& [a, b] : order) {
      const HH h = mesh_.find_halfedge(a, b);
      if (!h.is_valid()) continue;
      if (try_flip(mesh_.edge_handle(h))) ++flipped;
    }
    return flipped;
  }

  void check(const char* after) const {
    const std::string where = std::string("decimate: after a ") + after + ": ";
    check_closed_567(mesh_, where);
    for (const EH e : mesh_.edges()) {
      const Evaluation fresh = evaluate(e);
      const bool queued = queued_[at(e.idx())];
      if (fresh.allowed != queued || (queued && fresh.cost != std::get<0>(keys_[at(e.idx())]))) {
        const auto [a, b] = endpoints(e);
        throw std::logic_error(where + "stale cache for edge (" + std::to_string(a.idx()) + ", " +
                               std::to_string(b.idx()) + ")");
      }
    }
  }

  Mesh& mesh_;
  const DecimateOptions& options_;
  const numeric::SurfaceStars& surface_;
  std::vector<Quadric> quadrics_;
  std::vector<VertexIndex> correspondence_;
  std::vector<Key> keys_;
  std::vector<bool> queued_;
  std::set<Key> queue_;
};

}  // namespace

DecimateResult decimate(Mesh& mesh, const DecimateOptions& options) {
  check_decimate_options(options);
  for (const VH v : mesh.vertices()) {
    const std::size_t valence = mesh.valence(v);
    if (mesh.is_boundary(v) || valence < 5 || valence > 7) {
      throw std::invalid_argument("decimate: vertex " + std::to_string(v.idx()) + " has valence " +
                                  std::to_string(valence) + (mesh.is_boundary(v) ? " on a boundary" : ""));
    }
  }
  if (options.surface != nullptr) return Decimator(mesh, options, options.surface->stars()).run();
  const numeric::SurfaceStars own_surface(to_soup(mesh));
  return Decimator(mesh, options, own_surface).run();
}

}  // namespace mesh567::reference
