#include "reference/length_pass.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <optional>
#include <tuple>
#include <utility>

#include "core/decimation_rules.hpp"
#include "core/numeric/star_landing.hpp"

namespace mesh567::reference {
namespace {

using VH = Mesh::VertexHandle;
using FH = Mesh::FaceHandle;

VH handle(VertexIndex v) { return VH(static_cast<int>(v)); }
VertexIndex index(VH v) { return static_cast<VertexIndex>(v.idx()); }

//! Face f's corners in its orientation.
Triangle oriented_corners(const Mesh& mesh, FH f) {
  Triangle t{};
  std::size_t corner = 0;
  for (const VH w : mesh.fv_range(f)) t[corner++] = index(w);
  return t;
}

//! t, the same face, rotated to start at its corner v.
Triangle starting_at(const Triangle& t, VertexIndex v) {
  const std::size_t i = t[0] == v ? 0 : t[1] == v ? 1 : 2;
  return {t[i], t[(i + 1) % 3], t[(i + 2) % 3]};
}

//! Whether face t has the directed edge (a, b).
bool has_edge(const Triangle& t, VertexIndex a, VertexIndex b) {
  for (std::size_t i = 0; i < 3; ++i) {
    if (t[i] == a && t[(i + 1) % 3] == b) return true;
  }
  return false;
}

bool has_corner(const Triangle& t, VertexIndex v) { return t[0] == v || t[1] == v || t[2] == v; }

struct Edge {
  double length = 0.0;
  VertexIndex x = 0;
  VertexIndex y = 0;
};

class LengthPass {
 public:
  LengthPass(Mesh& mesh, const InputSurface& input_surface, const std::vector<Vec3>& normals,
             InversionCheck& inversion, const LengthTargets& targets, std::vector<VertexIndex>& correspondence,
             std::size_t& live_faces, EnhanceResult& result)
      : mesh_(mesh), input_surface_(input_surface), normals_(normals), inversion_(inversion), targets_(targets),
        correspondence_(correspondence), live_faces_(live_faces), result_(result) {}

  void run() {
    std::vector<Edge> short_edges = edges_where([&](double l) { return l < targets_.shortest; });
    std::sort(short_edges.begin(), short_edges.end(), [](const Edge& a, const Edge& b) {
      return std::tie(a.length, a.x, a.y) < std::tie(b.length, b.x, b.y);
    });
    for (const Edge& edge : short_edges) {
      // Collapses only lower the face count, so no later one is allowed either.
      if (live_faces_ < targets_.min_faces + 2) break;
      if (!is_edge(edge.x, edge.y) || !(length(edge.x, edge.y) < targets_.shortest)) continue;
      // The roles and the crease-edge test as they are at the visit; the first attempt that passes is made.
      const CollapseAttempts attempts = collapse_attempts(role(edge.x), role(edge.y), crease_edge(edge.x, edge.y));
      for (std::size_t i = 0; i < attempts.count; ++i) {
        const bool performed = attempts.removes_x[i] ? collapse(edge.x, edge.y) : collapse(edge.y, edge.x);
        if (performed) break;
      }
    }
    std::vector<Edge> long_edges = edges_where([&](double l) { return l > targets_.longest; });
    std::sort(long_edges.begin(), long_edges.end(), [](const Edge& a, const Edge& b) {
      if (a.length != b.length) return a.length > b.length;
      return std::tie(a.x, a.y) < std::tie(b.x, b.y);
    });
    for (const Edge& edge : long_edges) {
      // Splits only raise the face count.
      if (live_faces_ + 2 > targets_.max_faces) break;
      if (!is_edge(edge.x, edge.y) || !(length(edge.x, edge.y) > targets_.longest)) continue;
      if (split_allowed(role(edge.x), role(edge.y), crease_edge(edge.x, edge.y))) split(edge.x, edge.y);
    }
  }

 private:
  Vec3 position(VertexIndex v) const { return to_vec3(mesh_.point(handle(v))); }
  PlacedVertex current(VertexIndex v) const { return {position(v), correspondence_[v]}; }
  long valence(VertexIndex v) const { return static_cast<long>(mesh_.valence(handle(v))); }
  double length(VertexIndex x, VertexIndex y) const { return norm(position(y) - position(x)); }
  //! A crease or fixed vertex: 5.5.0's "feature" endpoint (a tip is free in this pass).
  bool feature(VertexIndex v) const {
    return v < input_surface_.features().size() && input_surface_.features()[v] && !input_surface_.tips()[v];
  }
  //! 5.5.0 "Roles": free unless a crease or fixed vertex (5.2; a vertex a split added is never one), as
  //! input vertex v is.
  LengthRole role(VertexIndex v) const {
    if (!feature(v)) return LengthRole::kFree;
    return input_surface_.creases()[v] ? LengthRole::kCrease : LengthRole::kFixed;
  }
  //! Whether the edge (x, y) is a crease edge of the mesh (5.5.0): its two faces' unit normals, canonical
  //! corners at the current positions, have a dot product below the input's rigidity.
  bool crease_edge(VertexIndex x, VertexIndex y) const {
    return is_crease_edge(x, y, opposite(x, y), opposite(y, x), [&](VertexIndex v) { return position(v); },
                          input_surface_.rigidity());
  }

  bool is_edge(VertexIndex x, VertexIndex y) const {
    return !mesh_.status(handle(x)).deleted() && !mesh_.status(handle(y)).deleted() &&
           mesh_.find_halfedge(handle(x), handle(y)).is_valid();
  }

  //! The third corner of the face on the directed edge (a, b).
  VertexIndex opposite(VertexIndex a, VertexIndex b) const {
    return index(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(mesh_.find_halfedge(handle(a), handle(b)))));
  }

  std::vector<VertexIndex> neighbours(VertexIndex v) const {
    std::vector<VertexIndex> n;
    for (const VH w : mesh_.vv_range(handle(v))) n.push_back(index(w));
    return n;
  }

  //! The edges (x < y) whose length passes `keep`, whatever their endpoints' roles (checked at the visit).
  template <class Keep>
  std::vector<Edge> edges_where(const Keep& keep) const {
    std::vector<Edge> edges;
    for (const Mesh::EdgeHandle e : mesh_.edges()) {
      const Mesh::HalfedgeHandle h = mesh_.halfedge_handle(e, 0);
      const VertexIndex a = index(mesh_.from_vertex_handle(h));
      const VertexIndex b = index(mesh_.to_vertex_handle(h));
      const VertexIndex x = std::min(a, b);
      const VertexIndex y = std::max(a, b);
      const double l = length(x, y);
      if (keep(l)) edges.push_back({l, x, y});
    }
    return edges;
  }

  struct CollapseVariant {
    std::optional<VertexIndex> spoke;
    long deviation = 0;
    std::vector<NewFace> faces;
  };

  //! The collapse of x into y followed by the flip of spoke (y, w), or nothing when that flip would make
  //! an existing edge or a valence outside 5..7. `collapsed` are the new faces of the plain collapse.
  std::optional<CollapseVariant> spoke_variant(const std::vector<NewFace>& collapsed, VertexIndex x, VertexIndex y,
                                               VertexIndex u1, VertexIndex u2, VertexIndex w) const {
    const auto face_on = [&](VertexIndex a, VertexIndex b) {
      return static_cast<std::size_t>(std::distance(
          collapsed.begin(), std::find_if(collapsed.begin(), collapsed.end(),
                                          [&](const NewFace& f) { return has_edge(f.corners, a, b); })));
    };
    const std::size_t first = face_on(y, w);
    const std::size_t second = face_on(w, y);
    const VertexIndex o1 = starting_at(collapsed[first].corners, y)[2];
    const VertexIndex o2 = starting_at(collapsed[second].corners, w)[2];
    // The collapse changes no edge between two vertices other than x and y.
    if (mesh_.find_halfedge(handle(o1), handle(o2)).is_valid()) return std::nullopt;
    const std::array<ValenceChange, 6> changes{{{y, valence(y), valence(x) - 4 - 1},
                                                {u1, valence(u1), -1},
                                                {u2, valence(u2), -1},
                                                {w, valence(w), -1},
                                                {o1, valence(o1), +1},
                                                {o2, valence(o2), +1}}};
    const std::optional<long> deviation = final_valence_deviation(changes);
    if (!deviation) return std::nullopt;
    CollapseVariant variant{w, *deviation, collapsed};
    const std::array<Vec3, 3> replaced{collapsed[first].replaced[0], collapsed[second].replaced[0], Vec3{}};
    variant.faces[first] = {{o2, w, o1}, replaced, 2};
    variant.faces[second] = {{o1, y, o2}, replaced, 2};
    return variant;
  }

  //! Removes x into its neighbour y, the survivor (either may be the larger index), when a variant and
  //! placement pass (5.5.0); whether it did. A feature survivor keeps its position and correspondence.
  bool collapse(VertexIndex x, VertexIndex y) {
    const VertexIndex u1 = opposite(x, y);
    const VertexIndex u2 = opposite(y, x);
    const std::vector<VertexIndex> around_x = neighbours(x);
    const std::vector<VertexIndex> around_y = neighbours(y);
    std::size_t common = 0;
    for (const VertexIndex w : around_y) {
      common += static_cast<std::size_t>(std::count(around_x.begin(), around_x.end(), w));
    }
    if (common != 2) return false;
    std::vector<VertexIndex> ring = around_x;
    ring.insert(ring.end(), around_y.begin(), around_y.end());
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    std::erase_if(ring, [&](VertexIndex v) { return v == x || v == y; });

    std::vector<FH> faces;
    for (const FH f : mesh_.vf_range(handle(x))) faces.push_back(f);
    for (const FH f : mesh_.vf_range(handle(y))) faces.push_back(f);
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    const auto at_current = [&](VertexIndex v) { return position(v); };
    double old_worst = 0.0;
    std::vector<NewFace> collapsed;
    for (const FH f : faces) {
      Triangle t = oriented_corners(mesh_, f);
      old_worst = std::max(old_worst, face_cosine(t, at_current));
      if (has_corner(t, x) && has_corner(t, y)) continue;
      const Vec3 normal = face_normal(t, at_current);
      for (VertexIndex& v : t) v = v == x ? y : v;
      collapsed.push_back({t, {normal}, 1});
    }

    std::vector<CollapseVariant> variants;
    if (collapse_valences_allowed(static_cast<unsigned>(valence(x)), static_cast<unsigned>(valence(y)),
                                  static_cast<unsigned>(valence(u1)), static_cast<unsigned>(valence(u2)))) {
      variants.push_back({std::nullopt, 0, collapsed});
    } else if (valence(x) + valence(y) - 4 <= 8) {
      for (const VertexIndex w : ring) {
        if (std::optional<CollapseVariant> variant = spoke_variant(collapsed, x, y, u1, u2, w)) {
          variants.push_back(std::move(*variant));
        }
      }
    }

    std::vector<PlacedVertex> placements;
    if (feature(y)) {
      placements.push_back(current(y));
    } else {
      const numeric::StarLanding midpoint = land_midpoint(input_surface_.stars(), position(x), correspondence_[x],
                                                          position(y), correspondence_[y]);
      placements = {{midpoint.point, midpoint.corner}, current(x), current(y)};
    }
    const double coverage = kCollapseCoverage * targets_.target;
    struct Choice {
      const CollapseVariant* variant;
      PlacedVertex placement;
      double worst;
    };
    std::optional<Choice> best;
    for (const CollapseVariant& variant : variants) {
      for (const PlacedVertex& placement : placements) {
        const auto at = [&](VertexIndex v) { return v == y ? placement : current(v); };
        const auto placed = [&](VertexIndex v) { return at(v).position; };
        const std::optional<double> worst = judge_new_faces(variant.faces, at, normals_, inversion_);
        if (!worst || !keeps_shape(*worst, old_worst)) continue;
        const bool near = std::all_of(ring.begin(), ring.end(), [&](VertexIndex r) {
          return norm(position(r) - placement.position) <= targets_.longest;
        });
        if (!near || !covered_by(position(x), variant.faces, placed, coverage) ||
            !covered_by(position(y), variant.faces, placed, coverage)) {
          continue;
        }
        if (!best || std::pair(variant.deviation, *worst) < std::pair(best->variant->deviation, best->worst)) {
          best = Choice{&variant, placement, *worst};
        }
      }
    }
    if (!best) return false;
    mesh_.collapse(mesh_.find_halfedge(handle(x), handle(y)));
    mesh_.set_point(handle(y), to_point(best->placement.position));
    correspondence_[y] = best->placement.correspondence;
    if (best->variant->spoke) {
      mesh_.flip(mesh_.edge_handle(mesh_.find_halfedge(handle(y), handle(*best->variant->spoke))));
    }
    live_faces_ -= 2;
    ++result_.collapses;
    return true;
  }

  //! Splits the long edge (x, y), x < y, and flips the link edge of the new vertex that a passing variant
  //! names (5.5.0).
  void split(VertexIndex x, VertexIndex y) {
    const VertexIndex c = opposite(x, y);
    const VertexIndex d = opposite(y, x);
    const auto n = static_cast<VertexIndex>(mesh_.n_vertices());
    const numeric::StarLanding midpoint =
        land_midpoint(input_surface_.stars(), position(x), correspondence_[x], position(y), correspondence_[y]);
    const PlacedVertex placed_n{midpoint.point, midpoint.corner};
    const auto at = [&](VertexIndex v) { return v == n ? placed_n : current(v); };
    const auto at_current = [&](VertexIndex v) { return position(v); };
    const std::array<Triangle, 4> split_faces{{{x, n, c}, {n, y, c}, {y, n, d}, {n, x, d}}};
    const Triangle face_c{x, y, c};
    const Triangle face_d{y, x, d};
    const double split_worst = std::max(face_cosine(face_c, at_current), face_cosine(face_d, at_current));
    struct Choice {
      VertexIndex e;
      VertexIndex s;
      double worst;
    };
    std::optional<Choice> best;
    for (const auto& link_edge : std::array<std::pair<VertexIndex, VertexIndex>, 4>{{{x, c}, {y, c}, {x, d}, {y, d}}}) {
      // Named copies: clang 14 cannot capture structured bindings.
      const VertexIndex e = link_edge.first;
      const VertexIndex s = link_edge.second;
      const VertexIndex t = s == c ? d : c;
      const std::size_t k = static_cast<std::size_t>(std::distance(
          split_faces.begin(), std::find_if(split_faces.begin(), split_faces.end(), [&](const Triangle& f) {
            return has_corner(f, e) && has_corner(f, s);
          })));
      // The split face on (e, s) is (a, b, n) and the face outside it (b, a, z); the flip makes them
      // (z, b, n) and (n, a, z).
      const Triangle inner = starting_at(split_faces[k], n);
      const VertexIndex a = inner[1];
      const VertexIndex b = inner[2];
      const VertexIndex z = opposite(b, a);
      if (z == x || z == y || z == c || z == d) continue;
      if (!split_flip_valences_allowed(static_cast<std::size_t>(valence(e)), static_cast<std::size_t>(valence(t)),
                                       static_cast<std::size_t>(valence(z)))) {
        continue;
      }
      const Triangle outside{b, a, z};
      const std::array<Vec3, 3> replaced{face_normal(face_c, at_current), face_normal(face_d, at_current),
                                         face_normal(outside, at_current)};
      std::vector<NewFace> made;
      for (std::size_t i = 0; i < split_faces.size(); ++i) {
        if (i != k) made.push_back({split_faces[i], replaced, 3});
      }
      made.push_back({{z, b, n}, replaced, 3});
      made.push_back({{n, a, z}, replaced, 3});
      const std::optional<double> worst = judge_new_faces(made, at, normals_, inversion_);
      if (!worst || !keeps_shape(*worst, std::max(split_worst, face_cosine(outside, at_current)))) continue;
      if (!best || *worst < best->worst) best = Choice{e, s, *worst};
    }
    if (!best) return;
    const Mesh::EdgeHandle edge = mesh_.edge_handle(mesh_.find_halfedge(handle(x), handle(y)));
    const VH added = mesh_.add_vertex(to_point(placed_n.position));
    correspondence_.push_back(placed_n.correspondence);
    mesh_.split(edge, added);
    mesh_.flip(mesh_.edge_handle(mesh_.find_halfedge(handle(best->e), handle(best->s))));
    live_faces_ += 2;
    ++result_.splits;
  }

  Mesh& mesh_;
  const InputSurface& input_surface_;
  const std::vector<Vec3>& normals_;
  InversionCheck& inversion_;
  const LengthTargets& targets_;
  std::vector<VertexIndex>& correspondence_;
  std::size_t& live_faces_;
  EnhanceResult& result_;
};

}  // namespace

void length_pass(Mesh& mesh, const InputSurface& input_surface, const std::vector<Vec3>& normals,
                 InversionCheck& inversion, const LengthTargets& targets, std::vector<VertexIndex>& correspondence,
                 std::size_t& live_faces, EnhanceResult& result) {
  LengthPass(mesh, input_surface, normals, inversion, targets, correspondence, live_faces, result).run();
}

}  // namespace mesh567::reference
