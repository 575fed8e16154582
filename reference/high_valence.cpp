#include "reference/high_valence.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "core/phases/pivot_plan.hpp"

namespace mesh567::reference {
namespace {

using VertexHandle = Mesh::VertexHandle;
using FaceHandle = Mesh::FaceHandle;

VertexIndex index(VertexHandle v) { return static_cast<VertexIndex>(v.idx()); }

void require_closed_manifold(const Mesh& mesh) {
  for (const auto v : mesh.all_vertices()) {
    if (mesh.status(v).deleted()) throw std::invalid_argument("remove_high_valence: mesh has deleted vertices");
  }
  for (const auto h : mesh.halfedges()) {
    if (mesh.is_boundary(h)) throw std::invalid_argument("remove_high_valence: mesh is not closed");
  }
}

// The ring in orientation order (each (p, r_i, r_{i+1}) is a face), starting at its smallest index.
std::vector<VertexHandle> oriented_ring(const Mesh& mesh, VertexHandle p) {
  VertexHandle first = mesh.to_vertex_handle(*mesh.cvoh_begin(p));
  for (const auto h : mesh.voh_range(p)) first = std::min(first, mesh.to_vertex_handle(h));
  std::vector<VertexHandle> ring{first};
  for (;;) {
    const auto next = mesh.to_vertex_handle(mesh.next_halfedge_handle(mesh.find_halfedge(p, ring.back())));
    if (next == first) return ring;
    ring.push_back(next);
  }
}

void add_face(Mesh& mesh, VertexHandle a, VertexHandle b, VertexHandle c) {
  if (!mesh.add_face(a, b, c).is_valid()) throw std::logic_error("remove_high_valence: split face rejected");
}

// Moves the pivot's edges to ring[start + 1 .. start + 4] onto a new vertex u at the pivot's position,
// which is joined to ring[start .. start + 5] and the pivot (ALGORITHM.md §3.2). Returns the pivot's new
// ring, rotated so that it ends with ring[start], u.
std::vector<VertexHandle> split(Mesh& mesh, VertexHandle p, const std::vector<VertexHandle>& ring,
                                std::size_t start, VertexHandle& u) {
  std::array<VertexHandle, 6> arc;
  for (std::size_t i = 0; i < 6; ++i) arc[i] = ring[(start + i) % ring.size()];
  std::array<FaceHandle, 5> old;
  for (std::size_t i = 0; i < 5; ++i) old[i] = mesh.face_handle(mesh.find_halfedge(p, arc[i]));
  const Mesh::Point at = mesh.point(p);  // a copy: add_vertex may reallocate the point array
  u = mesh.add_vertex(at);
  for (const FaceHandle f : old) mesh.delete_face(f, false);
  // This order fills the emptied fan from one side, so the hole stays a disk throughout.
  add_face(mesh, p, arc[0], u);
  for (std::size_t i = 0; i < 5; ++i) add_face(mesh, u, arc[i], arc[i + 1]);
  add_face(mesh, p, u, arc[5]);

  std::vector<VertexHandle> next;
  for (std::size_t i = 5; i < ring.size() + 1; ++i) next.push_back(ring[(start + i) % ring.size()]);
  next.push_back(u);
  return next;
}

}  // namespace

HighValenceResult remove_high_valence(Mesh& mesh, const HighValenceOptions& options) {
  require_closed_manifold(mesh);
  if (!(options.alpha > 0.0)) throw std::invalid_argument("remove_high_valence: alpha must be positive");
  HighValenceResult result;
  for (std::size_t i = 0; i < mesh.n_vertices(); ++i) {
    const VertexHandle p(static_cast<int>(i));
    const auto h = static_cast<int>(mesh.valence(p));
    if (h <= 7) continue;
    std::vector<VertexHandle> ring = oriented_ring(mesh, p);
    std::vector<VertexIndex> ring_indices;
    std::vector<Vec3> ring_positions;
    for (const VertexHandle r : ring) {
      ring_indices.push_back(index(r));
      ring_positions.push_back(to_vec3(mesh.point(r)));
    }
    const PivotPlan plan = plan_pivot(index(p), to_vec3(mesh.point(p)), ring_indices, ring_positions, options);
    PivotSplit record{index(p), h, {}, plan.arc_start};
    std::size_t start = plan.arc_start;
    while (ring.size() > 7) {
      VertexHandle u;
      ring = split(mesh, p, ring, start, u);
      mesh.set_point(u, to_point(plan.new_positions[record.new_vertices.size()]));
      record.new_vertices.push_back(index(u));
      start = ring.size() - 3;  // the next arc: [b', b, u, f, f', f''] around the last new vertex
    }
    result.vertices_added += record.new_vertices.size();
    result.pivots.push_back(std::move(record));
  }
  for (const auto f : mesh.faces()) {
    static_cast<void>(f);
    ++result.faces_after;
  }
  return result;
}

}  // namespace mesh567::reference
