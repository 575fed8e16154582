#include "core/phases/pivot_plan.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "core/numeric/face_geometry.hpp"
#include "core/numeric/flattened_star.hpp"

namespace mesh567 {
namespace {

using numeric::FlattenedStar;
using numeric::StarVertex;
using numeric::Vec2;
using Face = std::array<StarVertex, 3>;

//! The pivot's star after its splits with a given arc start (§3.2, §3.3): the faces that have a new
//! vertex, and each new vertex's neighbours.
struct SplitStar {
  std::vector<Face> faces;
  std::vector<std::vector<StarVertex>> neighbours;
};

SplitStar split_star(std::size_t ring_size, std::size_t arc_start) {
  std::vector<StarVertex> ring;
  for (std::size_t t = 0; t < ring_size; ++t) ring.push_back({StarVertex::Kind::ring, (arc_start + t) % ring_size});
  const StarVertex pivot{StarVertex::Kind::pivot, 0};
  SplitStar star;
  std::size_t start = 0;
  std::array<StarVertex, 6> arc;
  for (std::size_t added = 0; ring.size() > 7; ++added) {
    for (std::size_t i = 0; i < 6; ++i) arc[i] = ring[(start + i) % ring.size()];
    const StarVertex u{StarVertex::Kind::added, added};
    // A face (u, A_j, A_{j+1}) outlives every later split: later arcs only take the pivot's faces.
    for (std::size_t i = 0; i < 5; ++i) star.faces.push_back({u, arc[i], arc[i + 1]});
    std::vector<StarVertex> next;
    for (std::size_t i = 5; i < ring.size() + 1; ++i) next.push_back(ring[(start + i) % ring.size()]);
    next.push_back(u);
    ring = std::move(next);
    start = ring.size() - 3;
  }
  // The pivot's ring ends as ..., A_0, u_k, A_5 around the last split: its two faces with a new vertex.
  const std::size_t n = ring.size();
  star.faces.push_back({pivot, ring[n - 2], ring[n - 1]});
  star.faces.push_back({pivot, ring[n - 1], ring[0]});
  return star;
}

//! Neighbour lists in ascending mesh index: the pivot and the ring by their indices, then the new vertices,
//! which are appended after every existing vertex, in creation order.
void collect_neighbours(SplitStar& star, std::size_t added_count, VertexIndex pivot_index,
                        std::span<const VertexIndex> ring_indices) {
  star.neighbours.assign(added_count, {});
  for (const Face& f : star.faces) {
    for (const StarVertex& a : f) {
      if (a.kind != StarVertex::Kind::added) continue;
      for (const StarVertex& b : f) {
        if (!(b == a)) star.neighbours[a.index].push_back(b);
      }
    }
  }
  const auto key = [&](const StarVertex& q) {
    constexpr auto after_all = static_cast<std::size_t>(std::numeric_limits<VertexIndex>::max()) + 1;
    switch (q.kind) {
      case StarVertex::Kind::pivot: return static_cast<std::size_t>(pivot_index);
      case StarVertex::Kind::ring: return static_cast<std::size_t>(ring_indices[q.index]);
      case StarVertex::Kind::added: return after_all + q.index;
    }
    return after_all;
  };
  for (std::vector<StarVertex>& n : star.neighbours) {
    std::sort(n.begin(), n.end(), [&](const StarVertex& a, const StarVertex& b) { return key(a) < key(b); });
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
}

//! How a candidate's faces lie on the star (§3.5 step 3): how many fold over it, and the worst cosine.
struct Fold {
  std::size_t folding = 0;
  double worst_cosine = 1.0;
  bool better_than(const Fold& other) const {
    return folding < other.folding || (folding == other.folding && worst_cosine > other.worst_cosine);
  }
};

//! `sectors[j]`: the area vector n_j of the star's sector (p, r_j, r_{j+1}), the same for every candidate.
Fold fold_of(const SplitStar& star, const FlattenedStar& flat, std::span<const Vec3> sectors,
             const FlattenedStar::Relaxed& relaxed) {
  const std::span<const Vec3> ring = flat.ring();
  const auto in_plane = [&](const StarVertex& q) {
    return q.kind == StarVertex::Kind::pivot ? Vec2{}
           : q.kind == StarVertex::Kind::ring ? relaxed.plane[q.index]
                                              : relaxed.in_plane[q.index];
  };
  const auto in_space = [&](const StarVertex& q) {
    return q.kind == StarVertex::Kind::pivot ? flat.pivot()
           : q.kind == StarVertex::Kind::ring ? ring[q.index]
                                              : relaxed.positions[q.index];
  };
  Fold fold;
  for (const Face& f : star.faces) {
    const Vec2 a = in_plane(f[0]);
    const Vec2 b = in_plane(f[1]);
    const Vec2 c = in_plane(f[2]);
    const Vec2 centroid{((a.x + b.x) + c.x) / 3.0, ((a.y + b.y) + c.y) / 3.0};
    const std::size_t j = FlattenedStar::locate(centroid, relaxed.plane).index;
    const Vec3 face_normal = numeric::area_vector(in_space(f[0]), in_space(f[1]), in_space(f[2]));
    const double d = dot(face_normal, sectors[j]);
    const double scale = norm(face_normal) * norm(sectors[j]);
    if (!(d > 0.0)) ++fold.folding;
    fold.worst_cosine = std::min(fold.worst_cosine, scale > 0.0 ? d / scale : 0.0);
  }
  return fold;
}

//! Whether the pivot has two or more crease edges in its star (spokes p–r_j whose two sectors have unit
//! normals with dot < r): a crease vertex or a corner (§5.2), which enhancement does not move freely, so a
//! face that folds at it stays folded.
bool on_creases(const Vec3& pivot, std::span<const Vec3> ring, double rigidity) {
  const auto sector_normal = [&](std::size_t j) {
    return numeric::unit_normal(pivot, ring[j], ring[(j + 1) % ring.size()]);
  };
  std::size_t creases = 0;
  Vec3 before = sector_normal(ring.size() - 1);
  for (std::size_t j = 0; j < ring.size(); ++j) {
    const Vec3 after = sector_normal(j);
    if (dot(before, after) < rigidity) ++creases;
    before = after;
  }
  return creases >= 2;
}

}  // namespace

PivotPlan plan_pivot(VertexIndex pivot_index, const Vec3& pivot, std::span<const VertexIndex> ring_indices,
                     std::span<const Vec3> ring, const HighValenceOptions& options) {
  const std::size_t size = ring.size();
  const std::size_t added = (size - 2) / 3 - 1;
  const int iterations = std::max(options.relaxation_iterations, static_cast<int>((added + 1) / 2));
  const FlattenedStar flat(pivot, ring);
  // Only a crease pivot chooses (§3.5 step 5); every other one keeps s = 0 without scoring it.
  const bool may_choose = on_creases(pivot, ring, options.rigidity);
  std::vector<Vec3> sectors;
  if (may_choose) {
    for (std::size_t j = 0; j < size; ++j) {
      sectors.push_back(numeric::area_vector(pivot, ring[j], ring[(j + 1) % size]));
    }
  }
  const std::size_t candidates = std::min<std::size_t>(size, 32);
  PivotPlan best;
  Fold best_fold;
  for (std::size_t c = 0; c < candidates; ++c) {
    const std::size_t start = (c * size) / candidates;
    SplitStar star = split_star(size, start);
    collect_neighbours(star, added, pivot_index, ring_indices);
    FlattenedStar::Relaxed relaxed = flat.relax(star.neighbours, options.alpha, iterations);
    if (!may_choose) return {start, std::move(relaxed.positions)};
    const Fold fold = fold_of(star, flat, sectors, relaxed);
    if (c == 0 || fold.better_than(best_fold)) {
      best = {start, std::move(relaxed.positions)};
      best_fold = fold;
    }
    if (c == 0 && best_fold.folding == 0) break;
  }
  return best;
}

}  // namespace mesh567
