#include "optimized/length_pass.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <tuple>
#include <utility>

#include "core/canonical_triangle.hpp"
#include "core/decimation_rules.hpp"
#include "core/numeric/star_landing.hpp"

namespace mesh567::optimized {
namespace {

// Flips edge (p, q) inside `faces` by §5.5.1's formula: (p, q, o1), (q, p, o2) become (o2, q, o1) and
// (o1, p, o2). Returns the two faces' positions in `faces`, or nothing when (p, q) is not an edge of two.
std::optional<std::pair<std::size_t, std::size_t>> flip_within(std::vector<NewFace>& faces, Index p, Index q) {
  std::optional<std::size_t> first;
  std::optional<std::size_t> second;
  Index o1 = kInvalid;
  Index o2 = kInvalid;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Triangle& t = faces[i].corners;
    for (std::size_t k = 0; k < 3; ++k) {
      if (t[k] == p && t[(k + 1) % 3] == q) {
        first = i;
        o1 = t[(k + 2) % 3];
      }
      if (t[k] == q && t[(k + 1) % 3] == p) {
        second = i;
        o2 = t[(k + 2) % 3];
      }
    }
  }
  if (!first || !second) return std::nullopt;
  faces[*first].corners = {o2, q, o1};
  faces[*second].corners = {o1, p, o2};
  return std::pair{*first, *second};
}

// The third corner of the face of `faces` on the directed edge (p, q), or kInvalid.
Index third_corner(const std::vector<NewFace>& faces, Index p, Index q) {
  for (const NewFace& f : faces) {
    for (std::size_t k = 0; k < 3; ++k) {
      if (f.corners[k] == p && f.corners[(k + 1) % 3] == q) return f.corners[(k + 2) % 3];
    }
  }
  return kInvalid;
}

}  // namespace

LengthPass::LengthPass(HalfEdgeMesh& mesh, std::vector<VertexIndex>& correspondence, std::vector<LengthRole>& role,
                       double rigidity,
                       const numeric::SurfaceStars& stars, const std::vector<Vec3>& normals, InversionCheck& inversion,
                       ShapeCache& shapes, const LengthTargets& targets, std::vector<TopologyChange>& changes)
    : mesh_(mesh), correspondence_(correspondence), role_(role), rigidity_(rigidity), stars_(stars), normals_(normals),
      inversion_(inversion), shapes_(shapes), targets_(targets), changes_(changes) {}

double LengthPass::shape(Index h) {
  // face_cosine's value: the canonical corners of the face (tail, tip, opposite) of h.
  const Triangle c = canonical(Triangle{mesh_.tail(h), mesh_.tip(h), mesh_.opposite(h)});
  return shapes_.at(mesh_.face(h), mesh_.position(c[0]), mesh_.position(c[1]), mesh_.position(c[2]));
}

void LengthPass::forget_shapes_around(Index v) {
  const Index first = mesh_.out(v);
  Index g = first;
  do {
    shapes_.forget(mesh_.face(g));
    g = mesh_.rotate(g);
  } while (g != first);
}

double LengthPass::length(Index x, Index y) const { return norm(mesh_.position(y) - mesh_.position(x)); }

std::vector<LengthPass::Candidate> LengthPass::candidates(bool short_edges) const {
  std::vector<Candidate> found;
  for (Index e = 0; e < mesh_.edge_slots(); ++e) {
    if (!mesh_.edge_live(e)) continue;
    const Index h = HalfEdgeMesh::edge_halfedge(e);
    const Index x = std::min(mesh_.tail(h), mesh_.tip(h));
    const Index y = std::max(mesh_.tail(h), mesh_.tip(h));
    const double l = length(x, y);
    if (short_edges ? l < targets_.shortest : l > targets_.longest) found.push_back({l, x, y});
  }
  if (short_edges) {
    std::sort(found.begin(), found.end(),
              [](const Candidate& a, const Candidate& b) { return std::tie(a.length, a.x, a.y) < std::tie(b.length, b.x, b.y); });
  } else {
    std::sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& b) {
      return std::tie(b.length, a.x, a.y) < std::tie(a.length, b.x, b.y);
    });
  }
  return found;
}

void LengthPass::run(EnhanceResult& result) {
  for (const Candidate& c : candidates(true)) {
    if (!mesh_.vertex_live(c.x) || !mesh_.vertex_live(c.y)) continue;
    if (mesh_.live_faces() < targets_.min_faces + 2) break;
    const Index h = mesh_.find_halfedge(c.x, c.y);
    if (h == kInvalid || !(length(c.x, c.y) < targets_.shortest)) continue;
    const CollapseAttempts attempts = collapse_attempts(role_[c.x], role_[c.y], crease_between_features(h));
    for (std::size_t i = 0; i < attempts.count; ++i) {
      if (try_collapse(attempts.removes_x[i] ? h : HalfEdgeMesh::twin(h))) {
        ++result.collapses;
        break;
      }
    }
  }
  for (const Candidate& c : candidates(false)) {
    if (mesh_.live_faces() + 2 > targets_.max_faces) break;
    const Index h = mesh_.find_halfedge(c.x, c.y);
    if (h == kInvalid || !(length(c.x, c.y) > targets_.longest)) continue;
    if (!split_allowed(role_[c.x], role_[c.y], crease_between_features(h))) continue;
    if (try_split(h)) ++result.splits;
  }
}

bool LengthPass::crease_between_features(Index h) const {
  const Index x = mesh_.tail(h);
  const Index y = mesh_.tip(h);
  if (role_[x] == LengthRole::kFree || role_[y] == LengthRole::kFree) return false;
  const auto current = [&](Index v) -> const Vec3& { return mesh_.position(v); };
  return is_crease_edge(x, y, mesh_.opposite(h), mesh_.opposite(HalfEdgeMesh::twin(h)), current, rigidity_);
}

bool LengthPass::try_collapse(Index h) {
  const Index x = mesh_.tail(h);
  const Index y = mesh_.tip(h);
  const Index u1 = mesh_.opposite(h);
  const Index u2 = mesh_.opposite(HalfEdgeMesh::twin(h));
  const Index dx = mesh_.valence(x);
  const Index dy = mesh_.valence(y);
  const Index du1 = mesh_.valence(u1);
  const Index du2 = mesh_.valence(u2);
  const bool plain = collapse_valences_allowed(dx, dy, du1, du2);
  if (!plain && dx + dy - 4 > 8) return false;
  if (!mesh_.can_collapse(h)) return false;

  // The faces around x or y but not on (x, y), x replaced by y, each against its own normal; the old
  // worst over every face around x or y; R, their other neighbours.
  std::vector<NewFace> after;
  std::vector<Index> ring;
  double old_worst = 0.0;
  const auto current = [&](Index v) -> const Vec3& { return mesh_.position(v); };
  for (const Index v : {x, y}) {
    const Index first = mesh_.out(v);
    Index g = first;
    do {
      const Triangle t{v, mesh_.tip(g), mesh_.opposite(g)};
      old_worst = std::max(old_worst, shape(g));
      if (t[1] != x && t[1] != y) ring.push_back(t[1]);
      if (t[1] != x && t[1] != y && t[2] != x && t[2] != y) {
        NewFace face{{y, t[1], t[2]}, {face_normal(t, current)}, 1};
        after.push_back(face);
      }
      g = mesh_.rotate(g);
    } while (g != first);
  }
  std::sort(ring.begin(), ring.end());
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());

  // A feature survivor keeps its position (§5.5.0): the landed midpoint and P(x) are tried only for a free one.
  std::array<PlacedVertex, 3> placements{placed(y)};
  std::size_t placement_count = 1;
  if (role_[y] == LengthRole::kFree) {
    const numeric::StarLanding midpoint =
        land_midpoint(stars_, mesh_.position(x), correspondence_[x], mesh_.position(y), correspondence_[y]);
    placements = {PlacedVertex{midpoint.point, midpoint.corner}, placed(x), placed(y)};
    placement_count = 3;
  }
  const Vec3 from_x = mesh_.position(x);
  const Vec3 from_y = mesh_.position(y);

  struct Best {
    long deviation = 0;
    double worst = 0.0;
    PlacedVertex placement;
    Index spoke = kInvalid;
  };
  std::optional<Best> best;
  const auto try_variant = [&](const std::vector<NewFace>& faces, long deviation, Index spoke) {
    if (best && deviation > best->deviation) return;
    for (const PlacedVertex& placement : std::span(placements).first(placement_count)) {
      const bool near = std::all_of(ring.begin(), ring.end(), [&](Index r) {
        return norm(mesh_.position(r) - placement.position) <= targets_.longest;
      });
      if (!near) continue;
      // The coverage test before the faces' judgement: it needs no search of the input.
      const auto position = [&](Index v) -> const Vec3& { return v == y ? placement.position : mesh_.position(v); };
      const double coverage = kCollapseCoverage * targets_.target;
      if (!covered_by(from_x, faces, position, coverage) || !covered_by(from_y, faces, position, coverage)) continue;
      const auto at = [&](Index v) { return v == y ? placement : placed(v); };
      const std::optional<double> worst = judge_new_faces(faces, at, normals_, inversion_);
      if (!worst || !keeps_shape(*worst, old_worst)) continue;
      if (!best || deviation < best->deviation || (deviation == best->deviation && *worst < best->worst)) {
        best = Best{deviation, *worst, placement, spoke};
      }
    }
  };

  if (plain) {
    try_variant(after, 0, kInvalid);
  } else {
    const long merged_change = static_cast<long>(dx) - 4 - 1;
    for (const Index w : ring) {
      const Index o1 = third_corner(after, y, w);
      const Index o2 = third_corner(after, w, y);
      if (o1 == kInvalid || o2 == kInvalid || mesh_.find_halfedge(o1, o2) != kInvalid) continue;
      const std::array<ValenceChange, 6> changes{
          ValenceChange{y, static_cast<long>(dy), merged_change}, ValenceChange{u1, static_cast<long>(du1), -1},
          ValenceChange{u2, static_cast<long>(du2), -1},
          ValenceChange{w, static_cast<long>(mesh_.valence(w)), -1},
          ValenceChange{o1, static_cast<long>(mesh_.valence(o1)), +1},
          ValenceChange{o2, static_cast<long>(mesh_.valence(o2)), +1}};
      const std::optional<long> deviation = final_valence_deviation(changes);
      if (!deviation) continue;
      std::vector<NewFace> faces = after;
      const auto flipped = flip_within(faces, y, w);
      if (!flipped) continue;
      const auto [i, j] = *flipped;
      const Vec3 ni = after[i].replaced[0];
      const Vec3 nj = after[j].replaced[0];
      faces[i].replaced = {ni, nj};
      faces[i].replaced_count = 2;
      faces[j].replaced = {ni, nj};
      faces[j].replaced_count = 2;
      try_variant(faces, *deviation, w);
    }
  }
  if (!best) return false;
  // Every slot whose face the collapse and its spoke flip change or remove is a face of x or y now
  // (both faces on the spoke have y as a corner); the collapse keeps the slots of the faces it keeps.
  forget_shapes_around(x);
  forget_shapes_around(y);
  mesh_.collapse(h);
  mesh_.set_position(y, best->placement.position);
  correspondence_[y] = best->placement.correspondence;
  if (best->spoke != kInvalid) mesh_.flip(HalfEdgeMesh::edge(mesh_.find_halfedge(y, best->spoke)));
  changes_.push_back({TopologyChange::Kind::kCollapse, x, y, best->spoke, kInvalid, best->placement.position});
  return true;
}

bool LengthPass::try_split(Index h) {
  const Index x = mesh_.tail(h);
  const Index y = mesh_.tip(h);
  const Index c = mesh_.opposite(h);
  const Index d = mesh_.opposite(HalfEdgeMesh::twin(h));
  const numeric::StarLanding midpoint =
      land_midpoint(stars_, mesh_.position(x), correspondence_[x], mesh_.position(y), correspondence_[y]);
  const Index n = mesh_.vertex_slots();
  const auto current = [&](Index v) -> const Vec3& { return mesh_.position(v); };
  const Triangle xyc{x, y, c};
  const Triangle yxd{y, x, d};
  // The two split faces are replaced by every variant: their normals and shapes are computed once.
  const Vec3 normal_c = face_normal(xyc, current);
  const Vec3 normal_d = face_normal(yxd, current);
  const double split_worst = std::max(shape(h), shape(HalfEdgeMesh::twin(h)));

  struct Best {
    double worst = 0.0;
    Index e = kInvalid;
    Index s = kInvalid;
  };
  std::optional<Best> best;
  const std::array<std::pair<Index, Index>, 4> link_edges{{{x, c}, {y, c}, {x, d}, {y, d}}};
  for (const auto& [e, s] : link_edges) {
    const Index other_end = e == x ? y : x;
    const Index t = s == c ? d : c;
    const Index g = mesh_.find_halfedge(e, s);
    const Index outside = mesh_.opposite(g) == other_end ? HalfEdgeMesh::twin(g) : g;
    const Index z = mesh_.opposite(outside);
    if (z == x || z == y || z == c || z == d) continue;
    if (!split_flip_valences_allowed(mesh_.valence(e), mesh_.valence(t), mesh_.valence(z))) continue;
    const Triangle beyond{mesh_.tail(outside), mesh_.tip(outside), z};
    const std::array<Vec3, 3> replaced{normal_c, normal_d, face_normal(beyond, current)};
    std::vector<NewFace> faces{{{x, n, c}, replaced, 3}, {{n, y, c}, replaced, 3}, {{y, n, d}, replaced, 3},
                               {{n, x, d}, replaced, 3}, {beyond, replaced, 3}};
    if (!flip_within(faces, e, s)) continue;
    const auto at = [&](Index v) { return v == n ? PlacedVertex{midpoint.point, midpoint.corner} : placed(v); };
    const std::optional<double> worst = judge_new_faces(faces, at, normals_, inversion_);
    if (!worst) continue;
    if (!keeps_shape(*worst, std::max(split_worst, shape(outside)))) continue;
    if (!best || *worst < best->worst) best = Best{*worst, e, s};
  }
  if (!best) return false;
  // The split and its flip give new faces to slots of faces around x or y (the flipped link edge has one
  // of them as an end) and to new slots; the faces around x and the new vertex are listed below.
  forget_shapes_around(x);
  forget_shapes_around(y);
  const Index added = mesh_.split_edge(h, midpoint.point);
  correspondence_.push_back(midpoint.corner);
  role_.push_back(LengthRole::kFree);
  mesh_.flip(HalfEdgeMesh::edge(mesh_.find_halfedge(best->e, best->s)));
  for (const Index v : {x, added}) {
    const Index first = mesh_.out(v);
    Index g = first;
    do {
      rebuilt_faces_.push_back(mesh_.face(g));
      shapes_.grow(mesh_.face_slots());
      shapes_.forget(mesh_.face(g));
      g = mesh_.rotate(g);
    } while (g != first);
  }
  changes_.push_back({TopologyChange::Kind::kSplit, x, y, best->e, best->s, midpoint.point});
  return true;
}

}  // namespace mesh567::optimized
