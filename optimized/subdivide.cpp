#include "optimized/subdivide.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>
#include <vector>

#include "optimized/parallel_for.hpp"

namespace mesh567::optimized {
namespace {

// The fewest vertices, edges or faces worth a thread of their own: each costs tens of nanoseconds, and
// starting a thread tens of microseconds.
constexpr std::size_t kMinElementsPerThread = 4096;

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
  const auto in_parallel = [&](std::size_t count, const auto& body) {
    parallel_for(count, options.threads, kMinElementsPerThread, body);
  };

  // Ranks of the old edges (pairs a < b, lexicographic) and faces (rotated triples, lexicographic). Vertex
  // a ranks its edges to larger neighbours b and its faces whose other corners are both larger, in the
  // order of b (unique around a), after those of every smaller vertex: so a first counts them, the
  // counts summed over the smaller vertices give a's first ranks, and then every vertex ranks its own.
  std::vector<Index> first_edge(std::size_t{n} + 1, 0);  // first_edge[a + 1]: a's count, then summed
  std::vector<Index> first_face(std::size_t{n} + 1, 0);
  in_parallel(n, [&](std::size_t begin, std::size_t end) {
    for (auto a = static_cast<Index>(begin); a < end; ++a) {
      const Index start = mesh.out(a);
      Index h = start;
      do {
        if (mesh.tip(h) > a) {
          ++first_edge[a + 1];
          if (mesh.opposite(h) > a) ++first_face[a + 1];
        }
        h = mesh.rotate(h);
      } while (h != start);
    }
  });
  for (Index a = 0; a < n; ++a) {
    first_edge[a + 1] += first_edge[a];
    first_face[a + 1] += first_face[a];
  }
  const Index edges = first_edge[n];
  const Index faces = first_face[n];
  std::vector<Index> edge_rank(mesh.edge_slots(), kInvalid);
  std::vector<Index> face_rank(mesh.face_slots(), kInvalid);
  std::vector<Index> face_order(faces);  // by rank: the half-edge leaving the face's smallest corner
  in_parallel(n, [&](std::size_t begin, std::size_t end) {
    std::vector<std::pair<Index, Index>> around;
    for (auto a = static_cast<Index>(begin); a < end; ++a) {
      around.clear();
      const Index start = mesh.out(a);
      Index h = start;
      do {
        if (mesh.tip(h) > a) around.emplace_back(mesh.tip(h), h);
        h = mesh.rotate(h);
      } while (h != start);
      std::sort(around.begin(), around.end());
      Index edge = first_edge[a];
      Index face = first_face[a];
      for (const auto& [b, g] : around) {
        edge_rank[HalfEdgeMesh::edge(g)] = edge++;
        if (mesh.opposite(g) > a) {
          face_rank[mesh.face(g)] = face;
          face_order[face++] = g;
        }
      }
    }
  });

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
  in_parallel(mesh.edge_slots(), [&](std::size_t begin, std::size_t end) {
    for (auto e = static_cast<Index>(begin); e < end; ++e) {
      const Index rank = edge_rank[e];
      if (rank == kInvalid) continue;
      const Index h = HalfEdgeMesh::edge_halfedge(e);
      const Index a = std::min(mesh.tail(h), mesh.tip(h));
      const Index b = std::max(mesh.tail(h), mesh.tip(h));
      positions[n + 2 * rank] = third(positions[a], positions[b]);
      positions[n + 2 * rank + 1] = third(positions[b], positions[a]);
    }
  });
  in_parallel(faces, [&](std::size_t begin, std::size_t end) {
    for (auto f = static_cast<Index>(begin); f < end; ++f) {
      const Index h = face_order[f];
      const Vec3& a = positions[mesh.tail(h)];
      const Vec3& b = positions[mesh.tip(h)];
      const Vec3& c = positions[mesh.opposite(h)];
      positions[n + 2 * edges + f] = {(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0, (a.z + b.z + c.z) / 3.0};
    }
  });

  // An original vertex's outgoing half-edge is set by the highest-ranked old face around it, an edge
  // point's by the higher-ranked of the edge's two faces (below): the same choice as setting it for
  // every face in ascending rank, the last one winning, but with each entry written by one face only.
  std::vector<Index> last_face(n);
  in_parallel(n, [&](std::size_t begin, std::size_t end) {
    for (auto a = static_cast<Index>(begin); a < end; ++a) {
      Index last = 0;
      const Index start = mesh.out(a);
      Index h = start;
      do {
        last = std::max(last, face_rank[mesh.face(h)]);
        h = mesh.rotate(h);
      } while (h != start);
      last_face[a] = last;
    }
  });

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

  // Each old face writes its nine faces, their half-edges and the outgoing half-edges of the new
  // vertices it owns: nothing another face writes.
  in_parallel(faces, [&](std::size_t begin, std::size_t end) {
    for (auto f = static_cast<Index>(begin); f < end; ++f) {
      const Index hab = face_order[f];
      const Index hbc = mesh.next(hab);
      const Index hca = mesh.next(hbc);
      // The ten vertices of the nine faces, and whether this face sets their outgoing half-edge.
      enum : std::size_t { a, b, c, ab, ba, bc, cb, ca, ac, m };
      const std::array<Index, 10> vertex{mesh.tail(hab),       mesh.tip(hab),        mesh.tip(hbc),
                                         point_near_tail(hab), point_near_tail(hab ^ 1U),
                                         point_near_tail(hbc), point_near_tail(hbc ^ 1U),
                                         point_near_tail(hca), point_near_tail(hca ^ 1U),
                                         n + 2 * edges + f};
      const bool owns_ab = face_rank[mesh.face(hab ^ 1U)] < f;
      const bool owns_bc = face_rank[mesh.face(hbc ^ 1U)] < f;
      const bool owns_ca = face_rank[mesh.face(hca ^ 1U)] < f;
      const std::array<bool, 10> owns{last_face[vertex[a]] == f, last_face[vertex[b]] == f,
                                      last_face[vertex[c]] == f, owns_ab, owns_ab, owns_bc, owns_bc,
                                      owns_ca, owns_ca, true};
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
      const std::array<std::array<std::size_t, 3>, 9> corners{{{a, ab, ac},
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
          he_vertex[h] = vertex[corners[k][(i + 1) % 3]];
          he_face[h] = face;
          if (owns[corners[k][i]]) v_halfedge[vertex[corners[k][i]]] = h;
        }
      }
    }
  });

  result.ran = true;
  result.vertices_added = 2 * std::size_t{edges} + faces;
  result.faces_after = 9 * std::size_t{faces};
  mesh = HalfEdgeMesh::assemble(std::move(positions), std::move(he_next), std::move(he_vertex), std::move(he_face),
                                std::move(v_halfedge), std::move(f_halfedge));
  return result;
}

}  // namespace mesh567::optimized
