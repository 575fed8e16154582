#include "optimized/high_valence.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/numeric/flattened_star.hpp"
#include "optimized/uninitialized_allocator.hpp"

namespace mesh567::optimized {
namespace {

// Relaxes the new vertices in the pivot's flattened star and lifts them onto the star's triangles (§3.4).
// `ring` is the pivot's ring before its first split from its smallest index; the new vertices were
// appended in creation order, so they are consecutive.
void relax(HalfEdgeMesh& mesh, Index pivot, const std::vector<Index>& ring, const std::vector<Index>& moving,
           const HighValenceOptions& options) {
  const int iterations = std::max(options.relaxation_iterations, static_cast<int>((moving.size() + 1) / 2));
  const auto role = [&](Index w) -> numeric::StarVertex {
    if (w == pivot) return {numeric::StarVertex::Kind::pivot, 0};
    if (w >= moving.front()) return {numeric::StarVertex::Kind::added, static_cast<std::size_t>(w - moving.front())};
    const auto j = static_cast<std::size_t>(std::find(ring.begin(), ring.end(), w) - ring.begin());
    return {numeric::StarVertex::Kind::ring, j};
  };
  std::vector<std::vector<numeric::StarVertex>> neighbours;
  std::vector<Index> around;
  for (const Index u : moving) {
    around.clear();
    const Index start = mesh.out(u);
    Index h = start;
    do {
      around.push_back(mesh.tip(h));
      h = mesh.rotate(h);
    } while (h != start);
    std::sort(around.begin(), around.end());
    std::vector<numeric::StarVertex> roles;
    for (const Index w : around) roles.push_back(role(w));
    neighbours.push_back(std::move(roles));
  }
  std::vector<Vec3> ring_positions;
  ring_positions.reserve(ring.size());
  for (const Index r : ring) ring_positions.push_back(mesh.position(r));
  const std::vector<Vec3> relaxed =
      numeric::relax_on_star(neighbours, mesh.position(pivot), ring_positions, options.alpha, iterations);
  for (std::size_t i = 0; i < moving.size(); ++i) mesh.set_position(moving[i], relaxed[i]);
}

}  // namespace

HighValenceResult remove_high_valence(HalfEdgeMesh& mesh, const HighValenceOptions& options) {
  return remove_high_valence(mesh, mesh.valences(), options);
}

HighValenceResult remove_high_valence(HalfEdgeMesh& mesh, std::vector<Index> valence,
                                      const HighValenceOptions& options) {
  if (mesh.live_vertices() != mesh.vertex_slots()) {
    throw std::invalid_argument("remove_high_valence: mesh has deleted vertices");
  }
  if (!(options.alpha > 0.0)) throw std::invalid_argument("remove_high_valence: alpha must be positive");
  HighValenceResult result;
  // Each split adds a vertex, three edges and two faces; a vertex of valence h needs ceil((h - 7) / 3)
  // splits unless earlier splits raise it (then the arrays just grow). After subdivide_1_to_9, which
  // reserved exactly this, nothing is copied.
  std::size_t splits = 0;
  for (const Index h : valence) {
    if (h > 7) splits += (h - 5) / 3;
  }
  mesh.reserve_more(splits, 3 * splits, 2 * splits);
  // Valences kept up to date through the splits, so the visit does not walk around every vertex.
  reserve_huge(valence, valence.size() + splits);
  std::vector<Index> original_ring;
  // valence has an entry per vertex slot, new vertices included: the visit skips to the next one above 7.
  const auto next_pivot = [&](std::size_t from) {
    return static_cast<Index>(
        std::find_if(valence.begin() + static_cast<std::ptrdiff_t>(from), valence.end(), [](Index d) { return d > 7; }) -
        valence.begin());
  };
  for (Index p = next_pivot(0); p < valence.size(); p = next_pivot(p + 1)) {
    Index ring = valence[p];
    PivotSplit record{p, static_cast<int>(ring), {}};
    record.new_vertices.reserve((ring - 5) / 3);
    // The first arc starts at the ring's smallest index (§3.3).
    const Index first = mesh.out(p);
    Index start = first;
    for (Index g = mesh.rotate(first); g != first; g = mesh.rotate(g)) {
      if (mesh.tip(g) < mesh.tip(start)) start = g;
    }
    original_ring.clear();
    for (Index g = start;;) {
      original_ring.push_back(mesh.tip(g));
      g = mesh.rotate(g);
      if (g == start) break;
    }
    while (ring > 7) {
      Index last = start;
      for (int j = 0; j < 5; ++j) last = mesh.rotate(last);
      ++valence[mesh.tip(start)];
      ++valence[mesh.tip(last)];
      record.new_vertices.push_back(mesh.split_vertex(start, last));
      valence.push_back(7);
      ring -= 3;
      valence[p] = ring;
      // The split kept p -> A_0 (`start`), and p's ring now reads ..., b', A_0, u, A_5, ...: the next arc
      // starts at b', one step clockwise (§3.3).
      start = mesh.next(HalfEdgeMesh::twin(start));
    }
    relax(mesh, p, original_ring, record.new_vertices, options);
    result.vertices_added += record.new_vertices.size();
    result.pivots.push_back(std::move(record));
  }
  result.faces_after = mesh.live_faces();
  return result;
}

}  // namespace mesh567::optimized
