#include "optimized/enhance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstddef>
#include <optional>
#include <span>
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
#include "core/same_bits.hpp"
#include "optimized/length_pass.hpp"
#include "optimized/parallel_for.hpp"
#include "optimized/parallel_levels.hpp"

namespace mesh567::optimized {
namespace {

// The fewest vertices worth a thread of their own: a proposal costs about half a microsecond and a first
// correspondence a few, starting a thread a few tens.
constexpr std::size_t kMinVerticesPerThread = 256;
// The fewest vertices of one acceptance level worth a worker of their own: a decision costs under a
// microsecond, a level's hand-over (a barrier) a few.
constexpr std::size_t kMinVerticesPerLevelRange = 32;

// The acceptance pass decides the movable vertices in ascending index (§5.5.2), and a decision reads only
// the vertex's star: the positions and correspondences of the vertex and its neighbours (the shapes it
// caches are those of its own faces). So a decision depends on those of its movable lower-index neighbours
// alone. With level(v) = 0 when v has none, else 1 + their largest level, the vertices of one level are
// pairwise non-adjacent (of two neighbours the higher has the higher level) and share no face, and every
// vertex a decision depends on is in a lower level, while its higher-index neighbours are in higher ones:
// deciding the levels in order, the vertices of a level in any order or at once, decides every vertex
// from exactly what the sequential pass decides it from. order := the positions in `movable` (ascending
// vertex indices) by level, ascending within a level; level l is order[level_begin[l] .. level_begin[l + 1]).
// `level` is scratch space kept from one iteration to the next (one entry per vertex slot).
void acceptance_levels(const HalfEdgeMesh& mesh, std::span<const Index> movable, std::vector<std::size_t>& order,
                       std::vector<std::size_t>& level_begin, std::vector<int>& level) {
  level.assign(mesh.vertex_slots(), -1);
  std::vector<std::size_t> count;
  for (const Index v : movable) {
    int l = 0;
    const Index first = mesh.out(v);
    Index h = first;
    do {
      const Index w = mesh.tip(h);
      if (w < v && level[w] >= l) l = level[w] + 1;
      h = mesh.rotate(h);
    } while (h != first);
    level[v] = l;
    if (count.size() <= static_cast<std::size_t>(l)) count.resize(static_cast<std::size_t>(l) + 1, 0);
    ++count[static_cast<std::size_t>(l)];
  }
  level_begin.assign(count.size() + 1, 0);
  for (std::size_t l = 0; l < count.size(); ++l) level_begin[l + 1] = level_begin[l] + count[l];
  order.resize(movable.size());
  std::vector<std::size_t> next(level_begin.begin(), level_begin.end() - 1);
  for (std::size_t i = 0; i < movable.size(); ++i) order[next[static_cast<std::size_t>(level[movable[i]])]++] = i;
}

// faces := the canonical corners (§0.3) of the faces around v, slots := their face slots, so that the
// guard's tests walk the star once per vertex instead of once per test.
void faces_around(const HalfEdgeMesh& mesh, Index v, std::vector<Triangle>& faces, std::vector<Index>& slots) {
  faces.clear();
  slots.clear();
  const Index first = mesh.out(v);
  Index h = first;
  do {
    faces.push_back(canonical(Triangle{v, mesh.tip(h), mesh.opposite(h)}));
    slots.push_back(mesh.face(h));
    h = mesh.rotate(h);
  } while (h != first);
}

// One acceptance worker's scratch space for a vertex's faces and shapes, and its tally of rejected moves.
struct AcceptanceScratch {
  std::vector<Triangle> faces;
  std::vector<Index> face_slots;
  std::vector<double> moved_shapes;
  std::size_t rejected_moves = 0;
};

// The worst shape (largest_cosine, §0.3) of `faces` (around v, in `slots`) at the current positions.
double worst_cosine(std::span<const Triangle> faces, std::span<const Index> slots, const std::vector<Vec3>& current,
                    ShapeCache& shapes) {
  double worst = 0.0;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Triangle& t = faces[i];
    worst = std::max(worst, shapes.at(slots[i], current[t[0]], current[t[1]], current[t[2]]));
  }
  return worst;
}

// Whether every face of `faces` (around v) with v at x has largest_cosine at most `limit`: the faces
// after the first that exceeds it need not be computed. When it returns true, shapes[i] is face i's.
bool no_worse_than(std::span<const Triangle> faces, Index v, const Vec3& x, const std::vector<Vec3>& current,
                   double limit, std::vector<double>& shapes) {
  const auto at = [&](Index w) -> const Vec3& { return w == v ? x : current[w]; };
  shapes.clear();
  return std::all_of(faces.begin(), faces.end(), [&](const Triangle& t) {
    shapes.push_back(numeric::largest_cosine(at(t[0]), at(t[1]), at(t[2])));
    return shapes.back() <= limit;
  });
}

// The guard (§5.5.2): every face of `faces` (around v), with v at x and correspondence k and its other
// corners at `current` and `correspondence`, is not degenerate, is not inverted against the input unless
// it was, and stays upright if it was.
bool is_safe(std::span<const Triangle> faces, Index v, const Vec3& x, VertexIndex k, const std::vector<Vec3>& current,
             const std::vector<VertexIndex>& correspondence, const std::vector<Vec3>& normals,
             InversionCheck& inversion) {
  // A candidate that is where the vertex already is (a projection of a vertex on its star usually is)
  // leaves every face as it was: only the degeneracy test can fail.
  const bool unmoved = x == current[v] && k == correspondence[v];
  return std::all_of(faces.begin(), faces.end(), [&](const Triangle& t) {
    std::array<Vec3, 3> after{};
    for (std::size_t i = 0; i < 3; ++i) after[i] = t[i] == v ? x : current[t[i]];
    if (numeric::is_degenerate(after[0], after[1], after[2])) return false;
    if (unmoved) return true;
    std::array<VertexIndex, 3> hints{};
    for (std::size_t i = 0; i < 3; ++i) hints[i] = t[i] == v ? k : correspondence[t[i]];
    if (inversion.inverted(after[0], after[1], after[2], hints) &&
        !inversion.inverted(current[t[0]], current[t[1]], current[t[2]],
                            {correspondence[t[0]], correspondence[t[1]], correspondence[t[2]]})) {
      return false;
    }
    const Vec3 direction_before =
        (normals[correspondence[t[0]]] + normals[correspondence[t[1]]]) + normals[correspondence[t[2]]];
    if (!numeric::faces_along(current[t[0]], current[t[1]], current[t[2]], direction_before)) return true;
    std::array<Vec3, 3> corner_normal{};
    for (std::size_t i = 0; i < 3; ++i) corner_normal[i] = normals[t[i] == v ? k : correspondence[t[i]]];
    const Vec3 direction_after = (corner_normal[0] + corner_normal[1]) + corner_normal[2];
    return numeric::faces_along(after[0], after[1], after[2], direction_after);
  });
}

// The flip passes (§5.5.1) of one enhancement: run(true) makes one under the current positions and
// correspondences and counts its flips, repair flips and cap flips in the result; run(false) is the last pass (§5.5),
// without rule 6's regularity branch. Each flip is recorded in `changes`.
class FlipPass {
 public:
  //! Built after the correspondences are set: it tests every face for being inverted once.
  //! `shapes` is kept up to date with the flips (it must hold no value for a face the mesh does not have).
  FlipPass(HalfEdgeMesh& mesh, const std::vector<VertexIndex>& correspondence, const std::vector<Vec3>& normals,
           InversionCheck& inversion, ShapeCache& shapes, double flatness, std::vector<TopologyChange>& changes)
      : mesh_(mesh), correspondence_(correspondence), normals_(normals), inversion_(inversion), shapes_(shapes),
        flatness_(flatness), changes_(changes), valence_(mesh.valences()), may_be_inverted_(mesh.face_slots(), 0) {
    for (Index f = 0; f < mesh_.face_slots(); ++f) {
      if (!mesh_.face_live(f)) continue;
      const Index h = mesh_.face_halfedge(f);
      may_be_inverted_[f] = inverted(face(mesh_.tail(h), mesh_.tip(h), mesh_.opposite(h)));
    }
  }

  //! After a length pass: its operations changed valences, and its splits gave the faces around them
  //! slots that another face had (`rebuilt`, live or since deleted). The faces the pass made are not
  //! inverted (ALGORITHM.md 5.5.0), but a split keeps most faces of an endpoint's star as they were.
  void refresh(const std::vector<Index>& rebuilt) {
    valence_ = mesh_.valences();
    may_be_inverted_.resize(mesh_.face_slots(), 0);
    for (const Index f : rebuilt) {
      if (!mesh_.face_live(f)) continue;
      const Index h = mesh_.face_halfedge(f);
      may_be_inverted_[f] = inverted(face(mesh_.tail(h), mesh_.tip(h), mesh_.opposite(h)));
    }
  }

  void run(bool regularise, EnhanceResult& result) {
    regularise_ = regularise;
    // Only flips change valences, and they update valence_ as they go.
    edges_in_order();
    for (const auto& [a, b, e] : order_) {
      // Rule 1 for the endpoints first: it rules out most pairs without looking the edge up.
      if (valence_[a] < 6 || valence_[b] < 6) continue;
      const Index h = halfedge(a, b, e);
      if (h == kInvalid) continue;
      const Verdict verdict = judge(h);
      if (verdict == Verdict::kRefused) continue;
      const Index x = mesh_.tail(h), y = mesh_.tip(h), o1 = mesh_.opposite(h);
      const Index o2 = mesh_.opposite(HalfEdgeMesh::twin(h));
      // Rule 5: the two faces that take these slots are not inverted.
      may_be_inverted_[mesh_.face(h)] = 0;
      may_be_inverted_[mesh_.face(HalfEdgeMesh::twin(h))] = 0;
      shapes_.forget(mesh_.face(h));
      shapes_.forget(mesh_.face(HalfEdgeMesh::twin(h)));
      mesh_.flip(HalfEdgeMesh::edge(h));
      changes_.push_back({TopologyChange::Kind::kFlip, x, y, kInvalid, kInvalid, Vec3{}});
      --valence_[x];
      --valence_[y];
      ++valence_[o1];
      ++valence_[o2];
      ++result.flips;
      if (verdict == Verdict::kRepairs) ++result.repair_flips;
      if (verdict == Verdict::kCaps) ++result.cap_flips;
    }
  }

 private:
  struct Pair {
    Index a;
    Index b;
    Index edge;  // the edge joining a and b when the pass started
  };

  // order_ := the vertex pairs that are edges now, ascending by (min, max).
  void edges_in_order() {
    order_.clear();
    order_.reserve(mesh_.live_edges());
    for (Index a = 0; a < mesh_.vertex_slots(); ++a) {
      if (!mesh_.vertex_live(a)) continue;
      const std::size_t begin = order_.size();
      const Index first = mesh_.out(a);
      Index g = first;
      do {
        if (mesh_.tip(g) > a) order_.push_back({a, mesh_.tip(g), HalfEdgeMesh::edge(g)});
        g = mesh_.rotate(g);
      } while (g != first);
      std::sort(order_.begin() + static_cast<std::ptrdiff_t>(begin), order_.end(),
                [](const Pair& l, const Pair& r) { return l.b < r.b; });
    }
  }

  // The half-edge a -> b, or kInvalid. A flip gives its edge index new endpoints, so the edge the pair
  // started with is checked first and the star searched only when it was flipped away.
  Index halfedge(Index a, Index b, Index e) const {
    const Index h = HalfEdgeMesh::edge_halfedge(e);
    if (mesh_.tail(h) == a && mesh_.tip(h) == b) return h;
    if (mesh_.tail(h) == b && mesh_.tip(h) == a) return HalfEdgeMesh::twin(h);
    return mesh_.find_halfedge(a, b);
  }

  struct Face {
    std::array<Vec3, 3> p;
    Triangle t;
  };
  Face face(Index a, Index b, Index c) const {
    const Triangle t = canonical(Triangle{a, b, c});
    return {{mesh_.position(t[0]), mesh_.position(t[1]), mesh_.position(t[2])}, t};
  }
  static Vec3 normal(const Face& f) { return numeric::unit_normal(f.p[0], f.p[1], f.p[2]); }
  static double shape(const Face& f) { return numeric::largest_cosine(f.p[0], f.p[1], f.p[2]); }
  bool inverted(const Face& f) {
    return inversion_.inverted(f.p[0], f.p[1], f.p[2],
                               {correspondence_[f.t[0]], correspondence_[f.t[1]], correspondence_[f.t[2]]});
  }
  // Rule 5: upright and not inverted against the input face nearest to it.
  bool acceptable(const Face& f) {
    const Vec3 direction = (normals_[correspondence_[f.t[0]]] + normals_[correspondence_[f.t[1]]]) +
                           normals_[correspondence_[f.t[2]]];
    return numeric::faces_along(f.p[0], f.p[1], f.p[2], direction) && !inverted(f);
  }
  // Whether the face in slot `slot`, f, is inverted. Only a face that was inverted when the passes began
  // and has kept its slot since can be: no move makes a face inverted (§5.5.2 test 3), nor does a flip
  // (rule 5). So the test runs for those alone, and one found repaired is never tested again.
  bool inverted_in(Index slot, const Face& f) {
    if (!may_be_inverted_[slot]) return false;
    may_be_inverted_[slot] = inverted(f);
    return may_be_inverted_[slot] != 0;
  }

  enum class Verdict { kRefused, kImproves, kRepairs, kCaps };

  // Rules 1-6 of §5.5.1, or a repair or cap flip's tests, for the edge of h = x -> y.
  Verdict judge(Index h) {
    const Index x = mesh_.tail(h), y = mesh_.tip(h), o1 = mesh_.opposite(h);
    const Index o2 = mesh_.opposite(HalfEdgeMesh::twin(h));
    if (valence_[x] < 6 || valence_[y] < 6 || valence_[o1] > 6 || valence_[o2] > 6) return Verdict::kRefused;
    const Face f1 = face(x, y, o1), f2 = face(y, x, o2), g1 = face(o2, y, o1), g2 = face(o1, x, o2);
    if (numeric::is_degenerate(g1.p[0], g1.p[1], g1.p[2]) || numeric::is_degenerate(g2.p[0], g2.p[1], g2.p[2])) {
      return Verdict::kRefused;
    }
    const bool repair = inverted_in(mesh_.face(h), f1) || inverted_in(mesh_.face(HalfEdgeMesh::twin(h)), f2);
    // Most edges of a relaxed mesh fail rule 6, so it is tested before rule 2's walk around o1 and the
    // normals (only the conjunction of the rules matters).
    const bool regularises =
        regularise_ && flip_lowers_valence_deviation(valence_[x], valence_[y], valence_[o1], valence_[o2]);
    if (!repair && !regularises) {
      // max(a, b) < m implies a < m, so g2's shape is needed only when g1's is below m (std::max keeps
      // its first argument when the second is not larger, so the test below is the rule's as written).
      const double before = std::max(shapes_.at(mesh_.face(h), f1.p[0], f1.p[1], f1.p[2]),
                                     shapes_.at(mesh_.face(HalfEdgeMesh::twin(h)), f2.p[0], f2.p[1], f2.p[2]));
      const double shape1 = shape(g1);
      if (!(shape1 < before) || !(std::max(shape1, shape(g2)) < before)) return Verdict::kRefused;
    }
    if (mesh_.find_halfedge(o1, o2) != kInvalid) return Verdict::kRefused;
    const Vec3 m1 = normal(g1), m2 = normal(g2);
    const bool cap1 = !repair && numeric::is_cap(mesh_.position(o1), mesh_.position(x), mesh_.position(y));
    const bool cap2 = !repair && numeric::is_cap(mesh_.position(o2), mesh_.position(y), mesh_.position(x));
    if (repair) {
      if (!(dot(m1, m2) >= flatness_)) return Verdict::kRefused;
    } else if (cap1 != cap2) {
      // The cap's normal is left out: the other face's stands for the surface.
      const Vec3 n = cap1 ? normal(f2) : normal(f1);
      if (!(dot(m1, m2) >= flatness_) || !(dot(m1, n) >= flatness_) || !(dot(m2, n) >= flatness_)) {
        return Verdict::kRefused;
      }
    } else {
      const Vec3 n1 = normal(f1), n2 = normal(f2);
      if (!(dot(n1, n2) >= flatness_)) return Verdict::kRefused;
      for (const Vec3& m : {m1, m2}) {
        if (!(dot(m, n1) >= flatness_) || !(dot(m, n2) >= flatness_)) return Verdict::kRefused;
      }
    }
    if (!acceptable(g1) || !acceptable(g2)) return Verdict::kRefused;
    if (repair) return Verdict::kRepairs;
    return cap1 != cap2 ? Verdict::kCaps : Verdict::kImproves;
  }

  HalfEdgeMesh& mesh_;
  const std::vector<VertexIndex>& correspondence_;
  const std::vector<Vec3>& normals_;
  InversionCheck& inversion_;
  ShapeCache& shapes_;
  double flatness_;
  std::vector<TopologyChange>& changes_;
  bool regularise_ = true;
  std::vector<Index> valence_;
  std::vector<Pair> order_;
  std::vector<std::uint8_t> may_be_inverted_;  // by face slot
};

// Makes `changes` (in dense indices) on `mesh`; `live` maps dense indices to the mesh's and grows by the
// vertex each split appends to both, in the same order.
void make_changes(HalfEdgeMesh& mesh, std::vector<Index>& live, const std::vector<TopologyChange>& changes) {
  const auto flip = [&](Index a, Index b) { mesh.flip(HalfEdgeMesh::edge(mesh.find_halfedge(live[a], live[b]))); };
  for (const TopologyChange& change : changes) {
    switch (change.kind) {
      case TopologyChange::Kind::kFlip:
        flip(change.a, change.b);
        break;
      case TopologyChange::Kind::kCollapse:
        mesh.collapse(mesh.find_halfedge(live[change.a], live[change.b]));
        if (change.c != kInvalid) flip(change.b, change.c);
        break;
      case TopologyChange::Kind::kSplit:
        live.push_back(mesh.split_edge(mesh.find_halfedge(live[change.a], live[change.b]), change.position));
        flip(change.c, change.d);
        break;
    }
  }
}

}  // namespace

EnhanceResult enhance(HalfEdgeMesh& mesh, const InputSurface& input_surface, const EnhanceOptions& options) {
  if (!std::isfinite(options.speed) || !std::isfinite(options.slide_speed) || !std::isfinite(options.flip_flatness) ||
      options.iterations < 0) {
    throw std::invalid_argument(
        "enhance: speed, slide_speed and flip_flatness must be finite and iterations non-negative");
  }
  const std::vector<bool>& input_feature = input_surface.features();
  const std::vector<std::optional<CreaseEnds>>& input_crease = input_surface.creases();
  const Index slots = mesh.vertex_slots();
  // A feature vertex stays (fixed), slides along its crease or moves within its reach (a tip, §5.2);
  // feature marks the first two, which keep their correspondences and are not free in the length pass.
  std::vector<bool> feature(slots, false);
  std::vector<bool> fixed(slots, false);
  std::vector<bool> input_tip(slots, false);
  EnhanceResult result;
  for (Index v = 0; v < slots; ++v) {
    if (!mesh.vertex_live(v) || v >= input_feature.size() || !input_feature[v]) continue;
    if (mesh.position(v) != input_surface.positions()[v]) {
      throw std::invalid_argument("enhance: feature vertex " + std::to_string(v) +
                                  " is not at its input position (pin features during decimation)");
    }
    if (input_surface.tips()[v]) {
      input_tip[v] = true;
      ++result.tip_vertices;
      continue;
    }
    feature[v] = true;
    if (input_crease[v]) {
      ++result.sliding_vertices;
    } else {
      fixed[v] = true;
      ++result.fixed_vertices;
    }
  }

  // With no iteration there is no flip pass either (§5.5): nothing to copy, land or relax.
  if (options.iterations == 0) return result;
  const numeric::SurfaceStars& stars = input_surface.stars();
  const std::vector<Vec3> normals = numeric::vertex_normals(stars);
  // Decimation leaves most slots of the subdivided mesh dead, and walking stars spread over all of them
  // misses the cache at every step. The iterations run on a dense copy instead: to_soup numbers the live
  // vertices in ascending order, so every index comparison of §5 (canonical corners, visit orders,
  // ties) comes out as on the mesh itself; live[i] is dense vertex i's index in the mesh.
  HalfEdgeMesh dense = HalfEdgeMesh::from_soup(mesh.to_soup());
  std::vector<Index> live;
  live.reserve(dense.vertex_slots());
  for (Index v = 0; v < slots; ++v) {
    if (mesh.vertex_live(v)) live.push_back(v);
  }
  // The correspondences of the vertices that are not features come from where they are (§5.4).
  std::vector<VertexIndex> correspondence(live.size(), 0);
  std::vector<LengthRole> role(live.size(), LengthRole::kFree);
  for (Index i = 0; i < live.size(); ++i) {
    if (!feature[live[i]]) continue;
    role[i] = fixed[live[i]] ? LengthRole::kFixed : LengthRole::kCrease;
    correspondence[i] = live[i];
  }
  parallel_for(live.size(), options.threads, kMinVerticesPerThread, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      if (!feature[live[i]]) correspondence[i] = input_surface.nearest_corner(dense.position(static_cast<Index>(i)));
    }
  });
  // movable: the dense indices of the live vertices that are not fixed, ascending; crease[i] the slide
  // domain's ends of movable[i] when it is a crease vertex, whose correspondence is its own input vertex.
  // Vertices a split adds are neither fixed nor crease vertices.
  std::vector<Index> movable;
  std::vector<std::optional<CreaseEnds>> crease;
  const auto collect_movable = [&] {
    movable.clear();
    crease.clear();
    for (Index v = 0; v < dense.vertex_slots(); ++v) {
      if (!dense.vertex_live(v) || (v < live.size() && fixed[live[v]])) continue;
      movable.push_back(v);
      crease.push_back(role[v] == LengthRole::kCrease ? input_crease[live[v]] : std::nullopt);
    }
  };
  collect_movable();

  // Proposals come from the positions and correspondences at the start of the iteration (Jacobi), so
  // that they are computed in parallel before the acceptance pass, sequential in ascending index,
  // updates the mesh's positions in place: no proposal reads them after that.
  std::vector<Vec3> proposed;
  std::vector<VertexIndex> proposed_correspondence;
  // The acceptance pass runs level after level (acceptance_levels), each level's vertices spread over the
  // workers, each with its own scratch space and tally; on one thread, in ascending order.
  const unsigned workers = thread_count(options.threads);
  std::vector<AcceptanceScratch> scratch_by_worker(workers);
  std::vector<std::size_t> order;
  std::vector<std::size_t> level_begin;
  std::vector<int> level;
  ShapeCache shapes;
  shapes.reset(dense.face_slots());
  InversionCheck inversion(input_surface);
  // The guard's first tests need the neighbourhoods of these correspondences, whose searches are
  // independent of each other.
  inversion.prepare(correspondence, [&](std::size_t n, const auto& body) {
    parallel_for(n, options.threads, kMinVerticesPerThread, body);
  });
  // Every flip, collapse and split made on the dense copy, in order, to make on the mesh at the end.
  std::vector<TopologyChange> changes;
  FlipPass flip_pass(dense, correspondence, normals, inversion, shapes, options.flip_flatness, changes);
  const LengthTargets targets = length_targets(input_surface.area(), dense.live_faces());
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    if (options.equalise_lengths) {
      const std::size_t changes_before = changes.size();
      LengthPass length_pass(dense, correspondence, role, input_surface.rigidity(), stars, normals, inversion, shapes,
                             targets, changes);
      length_pass.run(result);
      if (changes.size() != changes_before) {
        collect_movable();
        flip_pass.refresh(length_pass.rebuilt_faces());
      }
    }
    flip_pass.run(true, result);
    proposed.resize(movable.size());
    proposed_correspondence.resize(movable.size());
    parallel_for(movable.size(), options.threads, kMinVerticesPerThread, [&](std::size_t begin, std::size_t end) {
      std::vector<Index> ring;
      for (std::size_t i = begin; i < end; ++i) {
        const Index v = movable[i];
        ring.clear();
        const Index first = dense.out(v);
        Index h = first;
        do {
          ring.push_back(dense.tip(h));
          h = dense.rotate(h);
        } while (h != first);
        if (crease[i]) {
          proposed[i] =
              slide_proposal(ring, dense.positions(), v, correspondence[v], *crease[i], stars, options.slide_speed);
          continue;
        }
        const numeric::StarLanding landing = relaxation_proposal(ring, dense.positions(), v, correspondence[v],
                                                                 normals[correspondence[v]], stars, options.speed);
        proposed[i] = landing.point;
        proposed_correspondence[i] = landing.corner;
      }
    });

    const std::vector<Vec3>& accepted = dense.positions();
    const auto decide = [&](std::size_t i, AcceptanceScratch& scratch) {
      const Index v = movable[i];
      std::vector<Triangle>& faces = scratch.faces;
      std::vector<Index>& face_slots = scratch.face_slots;
      faces_around(dense, v, faces, face_slots);
      // Dense vertices past the first live.size() are splits' and never tips.
      const bool tip = v < live.size() && input_tip[live[v]];
      const auto safe = [&](const Vec3& x, VertexIndex k) {
        if (tip && !within_tip_reach(x, input_surface.positions()[live[v]], targets.target)) return false;
        return is_safe(faces, v, x, k, accepted, correspondence, normals, inversion);
      };
      // shaped: whether keeps_angles held at shaped_at, whose shapes scratch.moved_shapes then holds.
      bool shaped = false;
      Vec3 shaped_at;
      const auto keeps_angles = [&](const Vec3& x) {
        shaped = no_worse_than(faces, v, x, accepted, worst_cosine(faces, face_slots, accepted, shapes),
                               scratch.moved_shapes);
        shaped_at = x;
        return shaped;
      };
      Vec3 position = accepted[v];
      const bool taken = crease[i] ? accept_slide(proposed[i], correspondence[v], position, safe, keeps_angles)
                                   : accept_move(stars, proposed[i], proposed_correspondence[i], position,
                                                 correspondence[v], safe, keeps_angles);
      if (taken) {
        // The faces around v have v at `position` now: their shapes are known if it is where
        // keeps_angles computed them (the same bits, so the same inputs).
        const bool known = shaped && same_bits(shaped_at, position);
        for (std::size_t j = 0; j < face_slots.size(); ++j) {
          if (known) {
            shapes.set(face_slots[j], scratch.moved_shapes[j]);
          } else {
            shapes.forget(face_slots[j]);
          }
        }
      }
      if (!taken) ++scratch.rejected_moves;
      dense.set_position(v, position);
    };
    if (workers == 1) {
      for (std::size_t i = 0; i < movable.size(); ++i) decide(i, scratch_by_worker[0]);
    } else {
      acceptance_levels(dense, movable, order, level_begin, level);
      parallel_levels(level_begin, options.threads, kMinVerticesPerLevelRange,
                      [&](std::size_t begin, std::size_t end, unsigned worker) {
                        for (std::size_t k = begin; k < end; ++k) decide(order[k], scratch_by_worker[worker]);
                      });
    }
    for (AcceptanceScratch& own : scratch_by_worker) {
      result.rejected_moves += own.rejected_moves;
      own.rejected_moves = 0;
    }
    ++result.iterations;
    if (options.on_progress) {
      options.on_progress(
          {Stage::enhance, result.iterations, static_cast<std::size_t>(options.iterations), dense.live_faces()});
    }
  }
  flip_pass.run(false, result);
  make_changes(mesh, live, changes);
  for (Index v = 0; v < dense.vertex_slots(); ++v) {
    if (dense.vertex_live(v)) mesh.set_position(live[v], dense.position(v));
  }
  return result;
}

}  // namespace mesh567::optimized
