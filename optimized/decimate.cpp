#include "optimized/decimate.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "core/canonical_triangle.hpp"
#include "core/decimation_rules.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/quadric.hpp"
#include "core/numeric/quadric_floor.hpp"
#include "core/numeric/surface_stars.hpp"
#include "core/same_bits.hpp"
#include "optimized/cached_valences.hpp"
#include "optimized/check.hpp"
#include "optimized/edge_queue.hpp"
#include "optimized/parallel_for.hpp"
#include "optimized/uninitialized_allocator.hpp"

namespace mesh567::optimized {
namespace {

using numeric::Quadric;

// Corners rotated so the smallest vertex index comes first, orientation kept (§0.3).
std::array<Index, 3> canonical(Index a, Index b, Index c) { return mesh567::canonical(std::array<Index, 3>{a, b, c}); }

struct Placement {
  Vec3 position{};
  VertexIndex correspondence = 0;
  bool keeps_b = false;  // the larger endpoint survives: it is pinned and the placement is its position
};

// A settled edge also keeps which of rule 5's placements its evaluation chose, so that collapsing it
// needs no second evaluation: every input of that choice is unchanged while the edge stays settled.
enum class Chosen : std::uint8_t { kProjected, kAtA, kAtB };

struct Evaluation {
  bool allowed = false;
  double cost = 0.0;
  Placement placement{};
  Placement projected{};  // placement() before rule 5's fallback: what the queue keeps for the edge
  Chosen chosen = Chosen::kProjected;  // which of rule 5's candidates placement is
};

// What the queue keeps for an edge. A *settled* edge's key is its exact key (cost, a, b); an *unsettled*
// one was touched by an operation and not evaluated since: its key (floor, a, b) is a lower bound of the
// exact key (§4.4; core/numeric/quadric_floor.hpp), and it is evaluated only when it reaches the top.
struct Queued {
  Placement projected{};
  bool settled = false;
  bool has_projection = false;  // projected is exact for the current endpoints (see Reuse)
  Chosen chosen = Chosen::kProjected;  // for a settled edge
};

// Whether evaluate may take an edge's projected placement from the queue. The queue's copy stays exact
// while the edge is queued: only a collapse changes a position, quadric or correspondence, and it first
// dequeues every edge of both endpoints; a flip keeps them all but gives its edge index new endpoints,
// which the key's endpoints reveal.
enum class Reuse : bool { kNo, kQueued };

// regularity_factor for every valence quadruple an allowed collapse can have, computed once by
// regularity_factor itself (so the same bits): the factor is part of every unsettled key, and
// std::ldexp is a library call.
class RegularityTable {
 public:
  explicit RegularityTable(unsigned regularity_weight) : weight_(regularity_weight) {
    for (unsigned i = 0; i < factor_.size(); ++i) {
      factor_[i] = regularity_factor(kLowest + (i >> 6U), kLowest + ((i >> 4U) & 3U), kLowest + ((i >> 2U) & 3U),
                                     kLowest + (i & 3U), weight_);
    }
  }
  double factor(unsigned da, unsigned db, unsigned du1, unsigned du2) const {
    const unsigned ia = da - kLowest;
    const unsigned ib = db - kLowest;
    const unsigned iu1 = du1 - kLowest;
    const unsigned iu2 = du2 - kLowest;
    if ((ia | ib | iu1 | iu2) > 3U) return regularity_factor(da, db, du1, du2, weight_);
    return factor_[(ia << 6U) | (ib << 4U) | (iu1 << 2U) | iu2];
  }

 private:
  static constexpr unsigned kLowest = 5;  // valences 5..8, two bits each
  unsigned weight_;
  std::array<double, 256> factor_{};
};

// The most faces around a vertex that the constructor's scratch space holds (valences are 5..7).
constexpr std::size_t kMostFans = 16;

// Below this many vertices per range a thread costs more than it saves.
constexpr std::size_t kMinVerticesPerThread = 16384;

class Decimator {
 public:
  // `valences`: mesh.valences(), every live one in 5..7; released once copied, before the large arrays
  // are allocated, so that it does not add to the peak memory.
  Decimator(HalfEdgeMesh& mesh, const DecimateOptions& options, const numeric::SurfaceStars& surface,
            std::vector<Index> valences)
      : mesh_(mesh),
        options_(options),
        surface_(surface),
        regularity_table_(options.regularity_weight),
        queue_(mesh.edge_slots()) {
    // Huge pages for the per-vertex arrays (optimized/uninitialized_allocator.hpp): collapses visit
    // vertices all over the mesh, and with 4 KiB pages nearly every quadric they read is a TLB miss.
    reserve_huge(valence_, valences.size());
    valence_.assign(valences.begin(), valences.end());
    std::vector<Index>().swap(valences);
    const Index slots = mesh_.vertex_slots();
    reserve_huge(quadrics_, slots);
    quadrics_.resize(slots);
    reserve_huge(correspondence_, slots);
    correspondence_.assign(slots, 0);
    reserve_huge(slack_, slots);
    slack_.assign(slots, 0.0);
    in_region_.assign((std::size_t{slots} + 63) / 64, 0);
    double reach = 0.0;
    for (const Vec3& p : surface.positions()) reach = std::max({reach, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    // Each vertex's start values depend on the mesh and S only (§0.4), so ranges of vertices run on
    // threads of their own; the largest coordinate is a maximum, whatever the split.
    const unsigned ranges = thread_count(options_.threads);
    std::vector<double> range_reach(ranges, 0.0);
    std::atomic<std::size_t> next_range{0};
    parallel_for(slots, options_.threads, kMinVerticesPerThread, [&](std::size_t begin, std::size_t end) {
      double far = 0.0;
      for (auto v = static_cast<Index>(begin); v < end; ++v) {
        if (!mesh_.vertex_live(v)) continue;
        quadrics_[v] = initial_quadric(v);
        correspondence_[v] = surface_.nearest_star_vertex(position(v));
        const Vec3& p = position(v);
        far = std::max({far, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
      }
      range_reach[next_range++] = far;
    });
    for (const double far : range_reach) reach = std::max(reach, far);
    // Every placement is a vertex position or a point landed on a triangle of S: inside the box of both
    // up to the closest-point formula's rounding, which the factor covers many times over.
    coordinate_bound_ = reach * 1.001;
    std::vector<std::pair<Index, EdgeKey>> candidates;
    for (Index e = 0; e < mesh_.edge_slots(); ++e) {
      if (!mesh_.edge_live(e)) continue;
      const Index h = ascending(e);
      if (valences_allow(h)) candidates.emplace_back(e, unsettled_key(h));
    }
    std::vector<Queued> unsettled(candidates.size());
    queue_.assign(std::move(candidates), std::move(unsettled));
  }

  DecimateResult run() {
    return run_collapse_loop(
        mesh_.live_faces(), options_,
        [&] {
          const std::optional<Evaluation> cheapest = settle_top();
          if (cheapest) collapse_cheapest(*cheapest);
          return cheapest.has_value();
        },
        [&] { return flip_pass(); });
  }

 private:
  bool pinned(Index v) const { return v < options_.pinned.size() && options_.pinned[v]; }
  const Vec3& position(Index v) const { return mesh_.position(v); }

  // §4.2: the face quadrics of v's faces summed in ascending order of their sorted corner triples.
  // Also sets v's slack (quadric_floor.hpp).
  Quadric initial_quadric(Index v) {
    // The faces are ordered by their small keys first and their quadrics computed in that order: sorting
    // (key, quadric) pairs moved 92 bytes per swap and zeroed the whole array for every vertex.
    struct StarFace {
      std::array<Index, 3> sorted;
      std::array<Index, 3> corners;  // canonical
    };
    std::array<StarFace, kMostFans> faces;
    std::size_t count = 0;
    const Index start = mesh_.out(v);
    Index g = start;
    do {
      MESH567_OPT_ASSERT(count < faces.size(), "valence above 16 during decimation");
      const std::array<Index, 3> c = canonical(v, mesh_.tip(g), mesh_.opposite(g));
      std::array<Index, 3> sorted = c;
      std::sort(sorted.begin(), sorted.end());
      faces[count++] = {sorted, c};
      g = mesh_.rotate_back(g);
    } while (g != start);
    std::sort(faces.begin(), faces.begin() + static_cast<std::ptrdiff_t>(count),
              [](const StarFace& l, const StarFace& r) { return l.sorted < r.sorted; });
    Quadric sum;
    double face_entries = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      const std::array<Index, 3>& c = faces[i].corners;
      const Quadric face = numeric::face_quadric(position(c[0]), position(c[1]), position(c[2]));
      sum = sum + face;
      face_entries += numeric::max_abs_entry(face);
    }
    slack_[v] = numeric::summed_slack(face_entries);
    return sum;
  }

  // The half-edge of e from its smaller endpoint to its larger.
  Index ascending(Index e) const {
    const Index h = HalfEdgeMesh::edge_halfedge(e);
    return mesh_.tail(h) < mesh_.tip(h) ? h : HalfEdgeMesh::twin(h);
  }

  EdgeKey key(Index e, const Evaluation& evaluation) const {
    const Index h = ascending(e);
    return {evaluation.cost, mesh_.tail(h), mesh_.tip(h)};
  }

  // §4.3: the quadric's target projected onto the stars of the endpoints' correspondences.
  Placement placement(Index a, Index b, const Quadric& q) const {
    const Placement at_a{position(a), correspondence_[a], false};
    const Placement at_b{position(b), correspondence_[b], true};
    if (pinned(a) && pinned(b)) return slide_lands_on_b(q, at_a.position, at_b.position) ? at_b : at_a;
    if (pinned(a)) return at_a;
    if (pinned(b)) return at_b;
    const numeric::SurfaceStars::Landing landing =
        surface_.land(unprojected_target(q, position(a), position(b)), correspondence_[a], correspondence_[b]);
    return {landing.point, landing.correspondence};
  }

  // A vertex's neighbours in clockwise order (rotate_back: one load per step): its faces are
  // (v, ring[k + 1 mod n], ring[k]).
  struct Ring {
    std::array<Index, 16> vertex{};
    std::size_t size = 0;
  };
  // `start`: any outgoing half-edge of the vertex (a known one saves the cold look-up of out(v)).
  Ring ring_of_out(Index start) const {
    Ring ring;
    Index g = start;
    do {
      MESH567_OPT_ASSERT(ring.size < ring.vertex.size(), "valence above 16 during decimation");
      ring.vertex[ring.size++] = mesh_.tip(g);
      g = mesh_.rotate_back(g);
    } while (g != start);
    return ring;
  }

  // §4.3 rule 5: every face around a or b but the two on (a, b) keeps its side and stays non-degenerate
  // with a and b moved to p.
  bool geometry_ok(Index a, const Ring& ring_a, Index b, const Ring& ring_b, const Vec3& p) const {
    for (const auto& [centre, other, ring] : {std::tuple{a, b, &ring_a}, std::tuple{b, a, &ring_b}}) {
      for (std::size_t k = 0; k < ring->size; ++k) {
        const Index x = ring->vertex[k + 1 == ring->size ? 0 : k + 1];
        const Index y = ring->vertex[k];
        if (x == other || y == other) continue;
        const std::array<Index, 3> c = canonical(centre, x, y);
        const Vec3& before0 = position(c[0]);
        const Vec3& before1 = position(c[1]);
        const Vec3& before2 = position(c[2]);
        const Vec3& after0 = c[0] == centre ? p : before0;
        const Vec3& after1 = c[1] == centre ? p : before1;
        const Vec3& after2 = c[2] == centre ? p : before2;
        const Vec3 n1 = numeric::area_vector(after0, after1, after2);
        if (!(dot(numeric::area_vector(before0, before1, before2), n1) > 0.0)) return false;
        if (degenerate(n1, after0, after1, after2)) return false;
      }
    }
    return true;
  }

  // numeric::is_degenerate(p0, p1, p2) for a face whose area vector n is already at hand: the same
  // arithmetic without computing n twice.
  static bool degenerate(const Vec3& n, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    const double l = std::max({squared_norm(p1 - p0), squared_norm(p2 - p1), squared_norm(p0 - p2)});
    return squared_norm(n) <= numeric::kDegenerateSine * numeric::kDegenerateSine * l * l;
  }

  static Index common_neighbours(const Ring& ring_a, const Ring& ring_b) {
    Index common = 0;
    for (std::size_t i = 0; i < ring_b.size; ++i) {
      for (std::size_t j = 0; j < ring_a.size; ++j) common += ring_b.vertex[i] == ring_a.vertex[j] ? 1U : 0U;
    }
    return common;
  }

  const Placement* queued_placement(Index e, Index a, Index b) const {
    if (!queue_.contains(e) || !queue_.value(e).has_projection) return nullptr;
    const EdgeKey& queued = queue_.key(e);
    return queued.a == a && queued.b == b ? &queue_.value(e).projected : nullptr;
  }

  // §4.3 rules 1-2 for the edge of h = a -> b, a < b. Most edges an operation touches fail rule 1 (every
  // 6-6 edge does), so rule 1 is tested alone first (opposite valences of 6 pass rule 2), before the
  // opposite vertices, two dependent loads each, are looked up.
  bool valences_allow(Index h) const {
    const unsigned da = valence_[mesh_.tail(h)];
    const unsigned db = valence_[mesh_.tip(h)];
    if (!collapse_valences_allowed(da, db, 6, 6)) return false;
    return collapse_valences_allowed(da, db, valence_[mesh_.opposite(h)],
                                     valence_[mesh_.opposite(HalfEdgeMesh::twin(h))]);
  }

  // §4.3's regularity factor of the edge of h.
  double regularity(Index h) const {
    return regularity_table_.factor(valence_[mesh_.tail(h)], valence_[mesh_.tip(h)], valence_[mesh_.opposite(h)],
                                    valence_[mesh_.opposite(HalfEdgeMesh::twin(h))]);
  }

  // A lower bound of the key evaluate() would give the edge of h = a -> b, a < b, if allowed: its cost
  // is Q(p) + (w r)|P(b) - P(a)|², rounded, with the same length term, and Q(p) >= -floor at any
  // placement p.
  EdgeKey unsettled_key(Index h) const {
    const Index a = mesh_.tail(h);
    const Index b = mesh_.tip(h);
    return {length_term(position(a), position(b), options_.length_weight, regularity(h)) -
                numeric::floor_of_sum(slack_[a], slack_[b], coordinate_bound_),
            a, b};
  }

  Evaluation evaluate(Index e, Reuse reuse = Reuse::kQueued) {
    Evaluation result;
    const Index h = ascending(e);
    const Index a = mesh_.tail(h);
    const Index b = mesh_.tip(h);
    if (!valences_allow(h)) return result;
    const Ring ring_a = ring_of_out(h);
    const Ring ring_b = ring_of_out(HalfEdgeMesh::twin(h));
    if (common_neighbours(ring_a, ring_b) != 2) return result;
    const Quadric q = quadrics_[a] + quadrics_[b];
    if (pinned(a) && pinned(b) && !crease_slides(q, position(a), position(b), options_.slide_tolerance)) return result;
    const Placement* queued = reuse == Reuse::kQueued ? queued_placement(e, a, b) : nullptr;
    result.projected = queued != nullptr ? *queued : placement(a, b, q);
    const Placement at_a{position(a), correspondence_[a], false};
    const Placement at_b{position(b), correspondence_[b], false};
    const std::optional<Placement> chosen =
        choose_placement(result.projected, at_a, at_b, pinned(a) || pinned(b),
                         [&](const Vec3& p) { return geometry_ok(a, ring_a, b, ring_b, p); });
    if (!chosen) return result;
    result.allowed = true;
    result.placement = *chosen;
    result.chosen = same_bits(*chosen, result.projected) ? Chosen::kProjected
                    : same_bits(*chosen, at_a)           ? Chosen::kAtA
                                                         : Chosen::kAtB;
    result.cost = collapse_cost(q, result.placement.position, position(a), position(b), options_.length_weight,
                                regularity(h));
    return result;
  }

  void store(Index e, const Evaluation& evaluation) {
    if (evaluation.allowed) {
      queue_.set(e, key(e, evaluation), Queued{evaluation.projected, true, true, evaluation.chosen});
    } else {
      queue_.erase(e);
    }
  }

  // After a collapse that may have changed e's admissibility or cost: out of the queue if its valences
  // forbid it, else queued unsettled, keeping a projected placement that is still exact. An edge whose
  // endpoints fail rule 1 is not queued, so it needs no look-up: a collapse only raises the survivor's
  // valence, and every edge of the survivor was dequeued; every other valence stayed or fell, so the
  // edge failed rule 1 before the collapse too, and a queued edge passes rules 1-2 after every
  // operation (each operation requeues or drops every edge whose valences it changed).
  void unsettle(Index e) {
    const Index h = ascending(e);
    const unsigned da = valence_[mesh_.tail(h)];
    const unsigned db = valence_[mesh_.tip(h)];
    if (!collapse_valences_allowed(da, db, 6, 6)) {
      MESH567_OPT_ASSERT(!queue_.contains(e), "a queued edge fails rule 1 after a collapse");
      return;
    }
    const unsigned du1 = valence_[mesh_.opposite(h)];
    const unsigned du2 = valence_[mesh_.opposite(HalfEdgeMesh::twin(h))];
    if (!collapse_valences_allowed(da, db, du1, du2)) {
      queue_.erase(e);
      return;
    }
    const Index a = mesh_.tail(h);
    const Index b = mesh_.tip(h);
    Queued queued;
    if (const Placement* kept = queued_placement(e, a, b)) {
      queued.projected = *kept;
      queued.has_projection = true;
    }
    queue_.set(e, unsettled_key(h), queued);
  }

  // The evaluation a settled edge e had when it was stored, which is what evaluate(e) would give now:
  // its key is exact, and the placement it chose is rebuilt from the projection kept with it or from the
  // endpoint it fell back to, whose position and correspondence are unchanged while e stays settled.
  Evaluation settled_evaluation(Index e) const {
    const Queued& queued = queue_.value(e);
    const EdgeKey& key = queue_.key(e);
    Evaluation result;
    result.allowed = true;
    result.cost = key.cost;
    result.projected = queued.projected;
    result.chosen = queued.chosen;
    switch (queued.chosen) {
      case Chosen::kProjected:
        result.placement = queued.projected;
        break;
      case Chosen::kAtA:
        result.placement = {position(key.a), correspondence_[key.a], false};
        break;
      case Chosen::kAtB:
        result.placement = {position(key.b), correspondence_[key.b], false};
        break;
    }
    return result;
  }

  // Evaluates unsettled edges from the top until a settled one is on top: that is the allowed edge of
  // smallest exact key, since every other allowed edge is queued with its exact key or a lower bound
  // of it. Returns its evaluation, or nothing when no edge is allowed.
  std::optional<Evaluation> settle_top() {
    std::optional<Evaluation> settled_now;
    Index settled_edge = kInvalid;
    while (!queue_.empty()) {
      const Index e = queue_.top();
      if (queue_.value(e).settled) {
        if (e == settled_edge) return settled_now;
        return settled_evaluation(e);
      }
      const Evaluation evaluation = evaluate(e);
      store(e, evaluation);
      if (evaluation.allowed) {
        settled_now = evaluation;
        settled_edge = e;
      }
    }
    return std::nullopt;
  }

  // Region membership is one bit per vertex, set for the region's few vertices and cleared when the next
  // region begins: the 2-ring that collect_near asks about then costs a bit in an array that stays in
  // cache instead of a cold cache line per vertex.
  // Each region vertex comes with an outgoing half-edge to start its walk from: the caller usually has
  // one at hand, and out(v) is a cold load.
  void begin_region() {
    for (const Index v : region_) in_region_[v >> 6U] &= ~(std::uint64_t{1} << (v & 63U));
    region_.clear();
    region_out_.clear();
  }
  void add_to_region(Index v, Index out) {
    if (in_region(v)) return;
    in_region_[v >> 6U] |= std::uint64_t{1} << (v & 63U);
    region_.push_back(v);
    region_out_.push_back(out);
  }
  bool in_region(Index v) const { return ((in_region_[v >> 6U] >> (v & 63U)) & 1U) != 0; }

  // The edges whose admissibility or cost an operation can have changed (§4.4), each once: every edge
  // with an endpoint in the region, and every edge opposite a vertex of `opposite_of` (its valence or
  // neighbours changed) that has no endpoint in the region. The reference re-evaluates a superset (every
  // edge with an endpoint in the closed neighbourhood of all changed vertices); the edges left out
  // depend on nothing that changed, which check_invariants verifies after every operation.
  //
  // With kRule1Only (after a collapse) it leaves out the edges whose endpoints' valences fail rule 1:
  // they are not queued and stay forbidden (unsettle), so nothing is to be done for them, and most of
  // the edges are such. A vertex of valence 7 has none that passes (every valence is at least 5).
  template <bool kRule1Only>
  void collect_near(std::span<const Index> opposite_of) {
    near_.clear();
    const auto passes = [](unsigned dv, unsigned dw) {
      return !kRule1Only || collapse_valences_allowed(dv, dw, 6, 6);
    };
    for (std::size_t i = 0; i < region_.size(); ++i) {
      const Index v = region_[i];
      const unsigned dv = valence_[v];
      if (kRule1Only && !collapse_valences_allowed(dv, 5, 6, 6)) continue;
      // dv steps (the cached valence): the loop's branches then do not wait for the walk's loads, and
      // the processor runs ahead into the next vertex's walk.
      const Index start = region_out_[i];
      Index g = start;
      for (unsigned k = 0; k < dv; ++k) {
        const Index w = mesh_.tip(g);
        if ((!in_region(w) || v < w) && passes(dv, valence_[w])) near_.push_back(HalfEdgeMesh::edge(g));
        g = mesh_.rotate_back(g);
      }
      MESH567_OPT_ASSERT(g == start, "cached valence differs from the vertex's fan");
    }
    const std::size_t inner = near_.size();
    for (const Index u : opposite_of) {
      const Index start = mesh_.out(u);
      Index g = start;
      do {
        const Index rim = mesh_.next(g);
        g = mesh_.rotate_back(g);
        const Index x = mesh_.tail(rim);
        const Index y = mesh_.tip(rim);
        if (in_region(x) || in_region(y) || !passes(valence_[x], valence_[y])) continue;
        const Index e = HalfEdgeMesh::edge(rim);
        if (std::find(near_.begin() + static_cast<std::ptrdiff_t>(inner), near_.end(), e) == near_.end()) {
          near_.push_back(e);
        }
      } while (g != start);
    }
  }

  // After a collapse into s with opposite vertices u1, u2: the closed neighbourhood of s (valences,
  // neighbour sets, the position of s) and the edges opposite u1 and u2. An edge opposite u with no
  // endpoint in N[s] depends on u only through d(u), which just fell by one: rule 2 and the regularity
  // factor.
  void collect_after_collapse(Index s, Index u1, Index u2) {
    begin_region();
    const Index start = mesh_.out(s);
    add_to_region(s, start);
    Index g = start;
    do {
      add_to_region(mesh_.tip(g), HalfEdgeMesh::twin(g));
      g = mesh_.rotate_back(g);
    } while (g != start);
    const std::array<Index, 2> opposite{u1, u2};
    collect_near<true>(opposite);
  }

  // Around a flip of (x, y) into (o1, o2): the four vertices (valences, neighbours, faces) and the edges
  // opposite them. Apart from (x, y) becoming (o1, o2) it is the same set before and after the flip.
  void collect_around_flip(const std::array<Index, 4>& quad) {
    begin_region();
    for (const Index v : quad) add_to_region(v, mesh_.out(v));
    collect_near<false>(quad);
  }

  // Dequeues every edge of the tail of `start`.
  void dequeue_around(Index start) {
    Index g = start;
    do {
      queue_.erase(HalfEdgeMesh::edge(g));
      g = mesh_.rotate_back(g);
    } while (g != start);
  }

  void collapse_cheapest(const Evaluation& evaluation) {
    const Index e = queue_.top();
    const Index h = ascending(e);
    const Index a = mesh_.tail(h);
    const Index b = mesh_.tip(h);
    const Index u1 = mesh_.opposite(h);
    const Index u2 = mesh_.opposite(HalfEdgeMesh::twin(h));
    const Index survivor = evaluation.placement.keeps_b ? b : a;
    dequeue_around(h);
    dequeue_around(HalfEdgeMesh::twin(h));
    const int merged = valence_[a] + valence_[b] - 4;
    quadrics_[survivor] = quadrics_[a] + quadrics_[b];
    slack_[survivor] = numeric::merged_slack(slack_[a], slack_[b], quadrics_[survivor]);
    mesh_.collapse(survivor == a ? HalfEdgeMesh::twin(h) : h);
    mesh_.set_position(survivor, evaluation.placement.position);
    correspondence_[survivor] = evaluation.placement.correspondence;
    valence_[survivor] = static_cast<std::uint8_t>(merged);
    --valence_[u1];
    --valence_[u2];
    collect_after_collapse(survivor, u1, u2);
    for (const Index near : near_) unsettle(near);
    if (options_.check_invariants) check("collapse");
  }

  Vec3 face_normal(Index h) const {
    const std::array<Index, 3> c = canonical(mesh_.tail(h), mesh_.tip(h), mesh_.opposite(h));
    return numeric::unit_normal(position(c[0]), position(c[1]), position(c[2]));
  }

  // §4.5 rules 1-4 for the edge of h = x -> y.
  bool flip_candidate(Index h) const {
    const Index t = HalfEdgeMesh::twin(h);
    const Index x = mesh_.tail(h);
    const Index y = mesh_.tip(h);
    const Index o1 = mesh_.opposite(h);
    const Index o2 = mesh_.opposite(t);
    if (!flip_valences_allowed(valence_[x], valence_[y], valence_[o1], valence_[o2])) return false;
    if (mesh_.find_halfedge(o1, o2) != kInvalid) return false;
    const Vec3 n1 = face_normal(h);
    const Vec3 n2 = face_normal(t);
    const std::array<Index, 3> new1 = canonical(o2, y, o1);
    const std::array<Index, 3> new2 = canonical(o1, x, o2);
    if (numeric::is_degenerate(position(new1[0]), position(new1[1]), position(new1[2])) ||
        numeric::is_degenerate(position(new2[0]), position(new2[1]), position(new2[2]))) {
      return false;
    }
    const std::array<Vec3, 8> around{numeric::unit_normal(position(new1[0]), position(new1[1]), position(new1[2])),
                                     numeric::unit_normal(position(new2[0]), position(new2[1]), position(new2[2])),
                                     n1,
                                     n2,
                                     face_normal(HalfEdgeMesh::twin(mesh_.next(h))),
                                     face_normal(HalfEdgeMesh::twin(mesh_.prev(h))),
                                     face_normal(HalfEdgeMesh::twin(mesh_.next(t))),
                                     face_normal(HalfEdgeMesh::twin(mesh_.prev(t)))};
    return flat_enough(around, n1, n2, options_.flip_flatness);
  }

  void flip_valences(Index x, Index y, Index o1, Index o2) {
    --valence_[x];
    --valence_[y];
    ++valence_[o1];
    ++valence_[o2];
  }

  bool try_flip(Index e) {
    const Index h = HalfEdgeMesh::edge_halfedge(e);
    if (!flip_candidate(h)) return false;
    const std::array<Index, 4> quad{mesh_.tail(h), mesh_.tip(h), mesh_.opposite(h),
                                    mesh_.opposite(HalfEdgeMesh::twin(h))};
    collect_around_flip(quad);
    std::size_t before = 0;
    for (const Index near : near_) before += queue_.contains(near) ? 1U : 0U;
    mesh_.flip(e);
    flip_valences(quad[0], quad[1], quad[2], quad[3]);
    collect_around_flip(quad);
    evaluations_.clear();
    std::size_t after = 0;
    for (const Index near : near_) {
      evaluations_.push_back(evaluate(near));
      after += evaluations_.back().allowed ? 1U : 0U;
    }
    if (after <= before) {
      mesh_.flip(e);
      flip_valences(quad[2], quad[3], quad[0], quad[1]);
      return false;
    }
    for (std::size_t i = 0; i < near_.size(); ++i) store(near_[i], evaluations_[i]);
    if (options_.check_invariants) check("flip");
    return true;
  }

  // §4.5: the edges existing at the start, in ascending (min, max) order, built vertex by vertex.
  std::size_t flip_pass() {
    std::vector<std::pair<Index, Index>> order;
    order.reserve(mesh_.live_edges());
    std::vector<Index> larger;
    for (Index a = 0; a < mesh_.vertex_slots(); ++a) {
      if (!mesh_.vertex_live(a)) continue;
      larger.clear();
      const Index start = mesh_.out(a);
      Index g = start;
      do {
        if (mesh_.tip(g) > a) larger.push_back(mesh_.tip(g));
        g = mesh_.rotate_back(g);
      } while (g != start);
      std::sort(larger.begin(), larger.end());
      for (const Index b : larger) order.emplace_back(a, b);
    }
    std::size_t flipped = 0;
    for (const auto& [a, b] : order) {
      const Index h = mesh_.find_halfedge(a, b);
      if (h == kInvalid) continue;
      if (try_flip(HalfEdgeMesh::edge(h))) ++flipped;
    }
    return flipped;
  }

  static bool same_bits(const Placement& l, const Placement& r) {
    return mesh567::same_bits(l.position, r.position) && l.correspondence == r.correspondence &&
           l.keeps_b == r.keeps_b;
  }

  void check(const char* after) {
    const std::string where = std::string("decimate: after a ") + after + ": ";
    if (const std::string problem = mesh_.validate(); !problem.empty()) throw std::logic_error(where + problem);
    if (const std::string problem = cached_valence_problem(mesh_, valence_); !problem.empty()) {
      throw std::logic_error(where + problem);
    }
    for (Index e = 0; e < mesh_.edge_slots(); ++e) {
      if (!mesh_.edge_live(e)) continue;
      const Evaluation fresh = evaluate(e, Reuse::kNo);
      if (!queue_.contains(e)) {
        if (fresh.allowed) throw std::logic_error(where + "allowed edge " + std::to_string(e) + " not queued");
        continue;
      }
      const Queued& queued = queue_.value(e);
      const EdgeKey& key = queue_.key(e);
      const Index h = ascending(e);
      const bool stale = key.a != mesh_.tail(h) || key.b != mesh_.tip(h) ||
                         (queued.settled && (!fresh.allowed || fresh.cost != key.cost)) ||
                         (fresh.allowed && !(key.cost <= fresh.cost)) ||
                         (fresh.allowed && queued.has_projection && !same_bits(fresh.projected, queued.projected)) ||
                         (queued.settled && fresh.allowed && !same_bits(fresh.placement, settled_evaluation(e).placement));
      if (stale) throw std::logic_error(where + "stale cache for edge " + std::to_string(e));
    }
  }

  HalfEdgeMesh& mesh_;
  const DecimateOptions& options_;
  const numeric::SurfaceStars& surface_;
  const RegularityTable regularity_table_;
  std::vector<Quadric> quadrics_;
  std::vector<VertexIndex> correspondence_;
  std::vector<std::uint8_t> valence_;  // 5..7 throughout, 8 at most for a moment
  std::vector<double> slack_;          // per vertex: its quadric's slack (quadric_floor.hpp)
  double coordinate_bound_ = 0.0;      // bounds every coordinate of every placement
  EdgeQueue<Queued> queue_;
  std::vector<std::uint64_t> in_region_;  // bit v: v is in region_
  std::vector<Index> region_;
  std::vector<Index> region_out_;  // an outgoing half-edge of each vertex of region_
  std::vector<Index> near_;
  std::vector<Evaluation> evaluations_;
};

}  // namespace

DecimateResult decimate(HalfEdgeMesh& mesh, const DecimateOptions& options) {
  check_decimate_options(options);
  // One sequential pass over the half-edges instead of a walk around every vertex.
  std::vector<Index> valences = mesh.valences();
  for (Index v = 0; v < mesh.vertex_slots(); ++v) {
    if (!mesh.vertex_live(v)) continue;
    if (valences[v] < 5 || valences[v] > 7) {
      throw std::invalid_argument("decimate: vertex " + std::to_string(v) + " has valence " +
                                  std::to_string(valences[v]));
    }
  }
  if (options.surface != nullptr) {
    return Decimator(mesh, options, options.surface->stars(), std::move(valences)).run();
  }
  const numeric::SurfaceStars own_surface(mesh.to_soup());
  return Decimator(mesh, options, own_surface, std::move(valences)).run();
}

}  // namespace mesh567::optimized
