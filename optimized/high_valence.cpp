#include "optimized/high_valence.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/phases/pivot_plan.hpp"
#include "optimized/uninitialized_allocator.hpp"

namespace mesh567::optimized {
namespace {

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
  std::vector<Vec3> ring_positions;
  // valence has an entry per vertex slot, new vertices included: the visit skips to the next one above 7.
  const auto next_pivot = [&](std::size_t from) {
    return static_cast<Index>(
        std::find_if(valence.begin() + static_cast<std::ptrdiff_t>(from), valence.end(), [](Index d) { return d > 7; }) -
        valence.begin());
  };
  for (Index p = next_pivot(0); p < valence.size(); p = next_pivot(p + 1)) {
    Index ring = valence[p];
    // The ring is read from its smallest index (§3.3).
    const Index first = mesh.out(p);
    Index start = first;
    for (Index g = mesh.rotate(first); g != first; g = mesh.rotate(g)) {
      if (mesh.tip(g) < mesh.tip(start)) start = g;
    }
    original_ring.clear();
    ring_positions.clear();
    for (Index g = start;;) {
      original_ring.push_back(mesh.tip(g));
      ring_positions.push_back(mesh.position(mesh.tip(g)));
      g = mesh.rotate(g);
      if (g == start) break;
    }
    const PivotPlan plan = plan_pivot(p, mesh.position(p), original_ring, ring_positions, options);
    PivotSplit record{p, static_cast<int>(ring), {}, plan.arc_start};
    record.new_vertices.reserve((ring - 5) / 3);
    for (std::size_t j = 0; j < plan.arc_start; ++j) start = mesh.rotate(start);
    while (ring > 7) {
      Index last = start;
      for (int j = 0; j < 5; ++j) last = mesh.rotate(last);
      ++valence[mesh.tip(start)];
      ++valence[mesh.tip(last)];
      const Index u = mesh.split_vertex(start, last);
      mesh.set_position(u, plan.new_positions[record.new_vertices.size()]);
      record.new_vertices.push_back(u);
      valence.push_back(7);
      ring -= 3;
      valence[p] = ring;
      // The split kept p -> A_0 (`start`), and p's ring now reads ..., b', A_0, u, A_5, ...: the next arc
      // starts at b', one step clockwise (§3.3).
      start = mesh.next(HalfEdgeMesh::twin(start));
    }
    result.vertices_added += record.new_vertices.size();
    result.pivots.push_back(std::move(record));
  }
  result.faces_after = mesh.live_faces();
  return result;
}

}  // namespace mesh567::optimized
