#include "optimized/subdivide.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>
#include <vector>

namespace mesh567::optimized {
namespace {

// The point a third of the way from `near` to `far`, as ALGORITHM.md §2.2 writes it.
Vec3 third(const Vec3& near, const Vec3& far) {
  return {(2.0 * near.x + far.x) / 3.0, (2.0 * near.y + far.y) / 3.0, (2.0 * near.z + far.z) / 3.0};
}

}  // namespace

SubdivideResult subdivide_1_to_9(HalfEdgeMesh& mesh, const SubdivideOptions& options) {
  const Index n = mesh.vertex_slots();
  if (mesh.live_vertices() != n) throw std::invalid_argument("subdivide_1_to_9: mesh has deleted vertices");
  SubdivideResult result;
  const std::vector<Index> valence = mesh.valences();
  const bool needed = std::any_of(valence.begin(), valence.end(), [](Index d) { return d > 7; });
  if (!needed && !options.force) {
    result.faces_after = mesh.live_faces();
    return result;
  }

  // Ranks of the old edges (pairs a < b, lexicographic) and faces (rotated triples, lexicographic), both
  // found by walking vertices in ascending order and sorting each vertex's few candidates by the second
  // vertex, which is unique around a vertex.
  std::vector<Index> edge_rank(mesh.edge_slots(), kInvalid);
  std::vector<Index> face_order;  // by rank: the half-edge leaving the face's smallest corner
  face_order.reserve(mesh.live_faces());
  Index edges = 0;
  std::vector<std::pair<Index, Index>> around;
  for (Index a = 0; a < n; ++a) {
    around.clear();
    const Index start = mesh.out(a);
    Index h = start;
    do {
      around.emplace_back(mesh.tip(h), h);
      h = mesh.rotate(h);
    } while (h != start);
    std::sort(around.begin(), around.end());
    for (const auto& [b, g] : around) {
      if (b > a) edge_rank[HalfEdgeMesh::edge(g)] = edges++;
    }
    for (const auto& [b, g] : around) {
      if (b > a && mesh.opposite(g) > a) face_order.push_back(g);
    }
  }
  const auto faces = static_cast<Index>(face_order.size());

  // Vertices: originals, then two per edge, then one per face (§2.2).
  // Room for the splits of high-valence removal, which usually follows: the original vertices keep their
  // valence, each vertex of valence h > 7 needs ceil((h - 7) / 3) splits of one vertex, three edges and
  // two faces each, and every other vertex has valence 6.
  std::size_t splits = 0;
  for (const Index h : valence) splits += h > 7 ? (h - 5) / 3 : 0;
  std::vector<Vec3> positions;
  positions.reserve(std::size_t{n} + 2 * std::size_t{edges} + faces + splits);
  positions.resize(std::size_t{n} + 2 * std::size_t{edges} + faces);
  std::copy(mesh.positions().begin(), mesh.positions().begin() + n, positions.begin());
  for (Index e = 0; e < mesh.edge_slots(); ++e) {
    const Index rank = edge_rank[e];
    if (rank == kInvalid) continue;
    const Index h = HalfEdgeMesh::edge_halfedge(e);
    const Index a = std::min(mesh.tail(h), mesh.tip(h));
    const Index b = std::max(mesh.tail(h), mesh.tip(h));
    positions[n + 2 * rank] = third(positions[a], positions[b]);
    positions[n + 2 * rank + 1] = third(positions[b], positions[a]);
  }
  for (Index f = 0; f < faces; ++f) {
    const Index h = face_order[f];
    const Vec3& a = positions[mesh.tail(h)];
    const Vec3& b = positions[mesh.tip(h)];
    const Vec3& c = positions[mesh.opposite(h)];
    positions[n + 2 * edges + f] = {(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0, (a.z + b.z + c.z) / 3.0};
  }

  // New edges: old edge of rank e gives segments 3e (at its smaller end), 3e + 1, 3e + 2, whose even
  // half-edges run from the smaller end towards the larger; face of rank f gives inner edges
  // 3E + 9f + k. Faces: 9f + k.
  const std::size_t new_edges = 3 * std::size_t{edges} + 9 * std::size_t{faces};
  IndexArray he_next;
  IndexArray he_vertex;
  IndexArray he_face;
  for (IndexArray* a : {&he_next, &he_vertex, &he_face}) {
    a->reserve(2 * new_edges + 6 * splits);
    a->resize(2 * new_edges);
  }
  IndexArray v_halfedge;
  v_halfedge.reserve(positions.size() + splits);
  v_halfedge.resize(positions.size());
  IndexArray f_halfedge;
  f_halfedge.reserve(9 * std::size_t{faces} + 2 * splits);
  f_halfedge.resize(9 * std::size_t{faces});

  // Half-edge of segment k (0 at `from`) of old half-edge h = from -> to, in the direction from -> to.
  const auto segment = [&](Index h, Index k) -> Index {
    const Index e = edge_rank[HalfEdgeMesh::edge(h)];
    return mesh.tail(h) < mesh.tip(h) ? 2 * (3 * e + k) : 2 * (3 * e + 2 - k) + 1;
  };
  // The edge point on old half-edge h one third from its tail.
  const auto point_near_tail = [&](Index h) -> Index {
    return n + 2 * edge_rank[HalfEdgeMesh::edge(h)] + (mesh.tail(h) < mesh.tip(h) ? 0U : 1U);
  };

  for (Index f = 0; f < faces; ++f) {
    const Index hab = face_order[f];
    const Index hbc = mesh.next(hab);
    const Index hca = mesh.next(hbc);
    const Index a = mesh.tail(hab), b = mesh.tip(hab), c = mesh.tip(hbc);
    const Index ab = point_near_tail(hab), ba = point_near_tail(hab ^ 1U);
    const Index bc = point_near_tail(hbc), cb = point_near_tail(hbc ^ 1U);
    const Index ca = point_near_tail(hca), ac = point_near_tail(hca ^ 1U);
    const Index m = n + 2 * edges + f;
    // Inner edges, even half-edge first in the listed direction.
    const Index base = 2 * (3 * edges + 9 * f);
    const auto inner = [&](Index k, bool forward) { return base + 2 * k + (forward ? 0U : 1U); };
    // k: 0 ab-ac, 1 ab-m, 2 ba-m, 3 ba-bc, 4 m-bc, 5 m-cb, 6 ac-m, 7 ca-m, 8 ca-cb
    const std::array<std::array<Index, 3>, 9> halfedges{{
        {segment(hab, 0), inner(0, true), segment(hca, 2)},    // (a, ab, ac)
        {segment(hab, 1), inner(2, true), inner(1, false)},    // (ab, ba, m)
        {segment(hab, 2), segment(hbc, 0), inner(3, false)},   // (ba, b, bc)
        {inner(1, true), inner(6, false), inner(0, false)},    // (ab, m, ac)
        {inner(4, true), segment(hbc, 1), inner(5, false)},    // (m, bc, cb)
        {inner(6, true), inner(7, false), segment(hca, 1)},    // (ac, m, ca)
        {inner(2, false), inner(3, true), inner(4, false)},    // (m, ba, bc)
        {inner(8, true), segment(hbc, 2), segment(hca, 0)},    // (ca, cb, c)
        {inner(7, true), inner(5, true), inner(8, false)},     // (ca, m, cb)
    }};
    const std::array<std::array<Index, 3>, 9> corners{{{a, ab, ac},
                                                       {ab, ba, m},
                                                       {ba, b, bc},
                                                       {ab, m, ac},
                                                       {m, bc, cb},
                                                       {ac, m, ca},
                                                       {m, ba, bc},
                                                       {ca, cb, c},
                                                       {ca, m, cb}}};
    for (Index k = 0; k < 9; ++k) {
      const Index face = 9 * f + k;
      f_halfedge[face] = halfedges[k][0];
      for (std::size_t i = 0; i < 3; ++i) {
        const Index h = halfedges[k][i];
        he_next[h] = halfedges[k][(i + 1) % 3];
        he_vertex[h] = corners[k][(i + 1) % 3];
        he_face[h] = face;
        v_halfedge[corners[k][i]] = h;
      }
    }
  }

  result.ran = true;
  result.vertices_added = 2 * std::size_t{edges} + faces;
  result.faces_after = 9 * std::size_t{faces};
  mesh = HalfEdgeMesh::assemble(std::move(positions), std::move(he_next), std::move(he_vertex), std::move(he_face),
                                std::move(v_halfedge), std::move(f_halfedge));
  return result;
}

}  // namespace mesh567::optimized
