#include "optimized/subdivide.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "optimized/parallel_for.hpp"

namespace mesh567::optimized {
namespace {

// The fewest vertices, edges or faces worth a thread of their own: each costs tens of nanoseconds, and
// starting a thread tens of microseconds.
constexpr std::size_t kMinElementsPerThread = 4096;

// ALGORITHM.md §2.3: every new vertex has valence 6.
constexpr Index kNewVertexValence = 6;

// The point a third of the way from `near` to `far`, as ALGORITHM.md §2.2 writes it.
Vec3 third(const Vec3& near, const Vec3& far) {
  return {(2.0 * near.x + far.x) / 3.0, (2.0 * near.y + far.y) / 3.0, (2.0 * near.z + far.z) / 3.0};
}

// Sorts a vertex's few (neighbour << 32 | half-edge) keys; insertion sort, as there are about three.
void sort_small(std::vector<std::uint64_t>& keys) {
  for (std::size_t i = 1; i < keys.size(); ++i) {
    const std::uint64_t key = keys[i];
    std::size_t j = i;
    for (; j > 0 && keys[j - 1] > key; --j) keys[j] = keys[j - 1];
    keys[j] = key;
  }
}

// The refined mesh's arrays, filled by the passes below.
struct Refined {
  std::vector<Vec3> positions;
  IndexArray he_next;
  IndexArray he_vertex;
  IndexArray he_face;
  IndexArray v_halfedge;
  IndexArray f_halfedge;
};

// Raw views of the refined half-edge and face arrays, for the loop that writes nine faces per old face:
// through them the compiler need not reload the vectors, nor the loop's constants after every store.
struct FaceWriter {
  Index* next;
  Index* vertex;
  Index* face_of;
  Index* face_halfedge;

  // Writes face `face` with half-edges h0, h1, h2 (in order around it) leaving v0, v1, v2.
  void emit(Index face, Index h0, Index h1, Index h2, Index v0, Index v1, Index v2) const {
    next[h0] = h1;
    next[h1] = h2;
    next[h2] = h0;
    vertex[h0] = v1;
    vertex[h1] = v2;
    vertex[h2] = v0;
    face_of[h0] = face;
    face_of[h1] = face;
    face_of[h2] = face;
    face_halfedge[face] = h0;
  }
};

}  // namespace

SubdivideResult subdivide_1_to_9(HalfEdgeMesh& mesh, const SubdivideOptions& options) {
  std::vector<Index> valence = mesh.valences();
  return subdivide_1_to_9(mesh, valence, options);
}

SubdivideResult subdivide_1_to_9(HalfEdgeMesh& mesh, std::vector<Index>& valence, const SubdivideOptions& options) {
  const Index n = mesh.vertex_slots();
  if (mesh.live_vertices() != n) throw std::invalid_argument("subdivide_1_to_9: mesh has deleted vertices");
  SubdivideResult result;
  const bool needed = std::any_of(valence.begin(), valence.end(), [](Index d) { return d > 7; });
  if (!needed && !options.force) {
    result.faces_after = mesh.live_faces();
    return result;
  }
  // Every live edge and face is ranked once, at its smallest vertex, so the counts are the live ones.
  const Index edges = mesh.live_edges();
  const Index faces = mesh.live_faces();
  const std::size_t vertices_after = std::size_t{n} + 2 * std::size_t{edges} + faces;
  const std::size_t edges_after = 3 * std::size_t{edges} + 9 * std::size_t{faces};
  const std::size_t faces_after = 9 * std::size_t{faces};
  // Room for the splits of high-valence removal, which usually follows: the original vertices keep their
  // valence, each vertex of valence h > 7 needs ceil((h - 7) / 3) splits of one vertex, three edges and
  // two faces each, and every other vertex has valence 6.
  std::size_t splits = 0;
  for (const Index h : valence) splits += h > 7 ? (h - 5) / 3 : 0;

  Refined out;
  reserve_huge(out.positions, vertices_after + splits);
  out.positions.resize(vertices_after);
  std::copy(mesh.positions().begin(), mesh.positions().begin() + n, out.positions.begin());
  for (IndexArray* a : {&out.he_next, &out.he_vertex, &out.he_face}) {
    a->reserve(2 * edges_after + 6 * splits);
    a->resize(2 * edges_after);
  }
  out.v_halfedge.reserve(vertices_after + splits);
  out.v_halfedge.resize(vertices_after);
  out.f_halfedge.reserve(faces_after + 2 * splits);
  out.f_halfedge.resize(faces_after);

  // Ranks of the old edges (pairs a < b, lexicographic) and faces (rotated triples, lexicographic). Vertex
  // a ranks its edges to larger neighbours b and its faces whose other corners are both larger, in the
  // order of b (unique around a), after those of every smaller vertex. The vertices are cut into chunks,
  // one per thread; each chunk counts its edges and faces first, when there is more than one, so that it
  // knows its first ranks. Only live elements are ranked and read back, so the arrays need no fill.
  const std::size_t chunks =
      std::max<std::size_t>(1, std::min<std::size_t>(thread_count(options.threads), n / kMinElementsPerThread));
  const auto chunk_begin = [&](std::size_t k) { return static_cast<Index>((n / chunks) * k + std::min(k, n % chunks)); };
  const auto each_chunk = [&](const auto& body) {
    parallel_for(chunks, options.threads, 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) body(k, chunk_begin(k), chunk_begin(k + 1));
    });
  };
  std::vector<Index> chunk_edges(chunks + 1, 0);  // chunk_edges[k]: the first edge rank of chunk k
  std::vector<Index> chunk_faces(chunks + 1, 0);
  if (chunks > 1) {
    each_chunk([&](std::size_t k, Index first, Index last) {
      Index edge_count = 0;
      Index face_count = 0;
      for (Index a = first; a < last; ++a) {
        const Index start = mesh.out(a);
        Index h = start;
        do {
          if (mesh.tip(h) > a) {
            ++edge_count;
            if (mesh.opposite(h) > a) ++face_count;
          }
          h = mesh.rotate(h);
        } while (h != start);
      }
      chunk_edges[k + 1] = edge_count;
      chunk_faces[k + 1] = face_count;
    });
    for (std::size_t k = 0; k < chunks; ++k) {
      chunk_edges[k + 1] += chunk_edges[k];
      chunk_faces[k + 1] += chunk_faces[k];
    }
  }

  // Ranking also places the new vertices (§2.2): edge e's two points at n + 2e and n + 2e + 1, face f's
  // centre at n + 2E + f. And it sets an original vertex's outgoing half-edge when the vertex ranks faces
  // itself: every new mesh array entry has one writer, the old face of highest rank around it (see below),
  // and for such a vertex that is the last face it ranks.
  IndexArray edge_rank(mesh.edge_slots());
  IndexArray face_rank(mesh.face_slots());
  IndexArray face_order(faces);  // by rank: the half-edge leaving the face's smallest corner
  const Index centres = n + 2 * edges;
  each_chunk([&](std::size_t k, Index first, Index last) {
    std::vector<std::uint64_t> around;
    Vec3* const position = out.positions.data();
    Index* const rank_of_edge = edge_rank.data();
    Index* const rank_of_face = face_rank.data();
    Index* const face_start = face_order.data();
    Index* const outgoing_of = out.v_halfedge.data();
    const Index points = n;
    const Index centre_points = centres;
    Index edge = chunk_edges[k];
    Index face = chunk_faces[k];
    for (Index a = first; a < last; ++a) {
      around.clear();
      const Index start = mesh.out(a);
      Index h = start;
      do {
        const Index b = mesh.tip(h);
        if (b > a) around.push_back(std::uint64_t{b} << 32U | h);
        h = mesh.rotate(h);
      } while (h != start);
      sort_small(around);
      const Vec3 pa = position[a];  // copies: the stores below could alias a reference
      Index outgoing = kInvalid;
      for (const std::uint64_t key : around) {
        const auto b = static_cast<Index>(key >> 32U);
        const auto g = static_cast<Index>(key);
        const Vec3 pb = position[b];
        position[points + 2 * edge] = third(pa, pb);
        position[points + 2 * edge + 1] = third(pb, pa);
        rank_of_edge[HalfEdgeMesh::edge(g)] = edge;
        const Index c = mesh.opposite(g);
        if (c > a) {
          const Vec3 pc = position[c];
          position[centre_points + face] = {(pa.x + pb.x + pc.x) / 3.0, (pa.y + pb.y + pc.y) / 3.0,
                                           (pa.z + pb.z + pc.z) / 3.0};
          rank_of_face[mesh.face(g)] = face;
          face_start[face++] = g;
          outgoing = 2 * (3 * edge);  // segment 0 of a -> b, which starts a's new face (a, ab, ac)
        }
        ++edge;
      }
      outgoing_of[a] = outgoing;
    }
  });

  // New edges: old edge of rank e gives segments 3e (at its smaller end), 3e + 1, 3e + 2, whose even
  // half-edges run from the smaller end towards the larger; face of rank f gives inner edges
  // 3E + 9f + k. Faces: 9f + k.
  // Half-edge of segment k (0 at `from`) of old half-edge h = from -> to, in the direction from -> to.
  const auto segment = [&](Index h, Index k) -> Index {
    const Index e = edge_rank[HalfEdgeMesh::edge(h)];
    return mesh.tail(h) < mesh.tip(h) ? 2 * (3 * e + k) : 2 * (3 * e + 2 - k) + 1;
  };

  // An original vertex that ranks no face gets its outgoing half-edge from the highest-ranked old face
  // around it: segment 0 of its old half-edge in that face, which starts its corner face there.
  parallel_for(n, options.threads, kMinElementsPerThread, [&](std::size_t begin, std::size_t end) {
    for (auto a = static_cast<Index>(begin); a < end; ++a) {
      if (out.v_halfedge[a] != kInvalid) continue;
      const Index start = mesh.out(a);
      Index best = start;
      Index h = mesh.rotate(start);
      while (h != start) {
        if (face_rank[mesh.face(h)] > face_rank[mesh.face(best)]) best = h;
        h = mesh.rotate(h);
      }
      out.v_halfedge[a] = segment(best, 0);
    }
  });

  // Each old face writes its nine faces, their half-edges and the outgoing half-edges of the new vertices
  // it owns: its centre, and the points of each of its edges whose other face has the lower rank. So
  // every entry has one writer, and the same one as if the faces were written in ascending rank, each
  // overwriting, which is what fixes every vertex's outgoing half-edge.
  parallel_for(faces, options.threads, kMinElementsPerThread, [&](std::size_t begin, std::size_t end) {
    const FaceWriter writer{out.he_next.data(), out.he_vertex.data(), out.he_face.data(), out.f_halfedge.data()};
    Index* const outgoing = out.v_halfedge.data();
    const Index* const rank_of_edge = edge_rank.data();
    const Index* const rank_of_face = face_rank.data();
    const Index points = n;
    const Index centre_points = centres;
    const Index inner_halfedges = 6 * edges;
    for (auto f = static_cast<Index>(begin); f < end; ++f) {
      const Index hab = face_order[f];
      const Index hbc = mesh.next(hab);
      const Index hca = mesh.next(hbc);
      const Index a = mesh.tail(hab);  // the smallest corner: a -> b runs forwards, c -> a backwards
      const Index b = mesh.tip(hab);
      const Index c = mesh.tip(hbc);
      const Index eab = rank_of_edge[HalfEdgeMesh::edge(hab)];
      const Index ebc = rank_of_edge[HalfEdgeMesh::edge(hbc)];
      const Index eca = rank_of_edge[HalfEdgeMesh::edge(hca)];
      const bool bc_forward = b < c;
      // Segments k of a -> b, b -> c and c -> a, each in that direction.
      const Index sab0 = 6 * eab;
      const Index sab1 = sab0 + 2;
      const Index sab2 = sab0 + 4;
      const Index sbc0 = bc_forward ? 6 * ebc : 6 * ebc + 5;
      const Index sbc1 = bc_forward ? 6 * ebc + 2 : 6 * ebc + 3;
      const Index sbc2 = bc_forward ? 6 * ebc + 4 : 6 * ebc + 1;
      const Index sca0 = 6 * eca + 5;
      const Index sca1 = 6 * eca + 3;
      const Index sca2 = 6 * eca + 1;
      // The edge points, xy one third from x towards y, and the centre.
      const Index ab = points + 2 * eab;
      const Index ba = ab + 1;
      const Index bc = points + 2 * ebc + (bc_forward ? 0U : 1U);
      const Index cb = points + 2 * ebc + (bc_forward ? 1U : 0U);
      const Index ac = points + 2 * eca;
      const Index ca = ac + 1;
      const Index m = centre_points + f;
      // Inner edges k, even half-edge in the listed direction:
      // 0 ab-ac, 1 ab-m, 2 ba-m, 3 ba-bc, 4 m-bc, 5 m-cb, 6 ac-m, 7 ca-m, 8 ca-cb.
      const Index i0 = inner_halfedges + 18 * f;
      const Index i1 = i0 + 2;
      const Index i2 = i0 + 4;
      const Index i3 = i0 + 6;
      const Index i4 = i0 + 8;
      const Index i5 = i0 + 10;
      const Index i6 = i0 + 12;
      const Index i7 = i0 + 14;
      const Index i8 = i0 + 16;
      const Index face = 9 * f;
      writer.emit(face + 0, sab0, i0, sca2, a, ab, ac);
      writer.emit(face + 1, sab1, i2, i1 + 1, ab, ba, m);
      writer.emit(face + 2, sab2, sbc0, i3 + 1, ba, b, bc);
      writer.emit(face + 3, i1, i6 + 1, i0 + 1, ab, m, ac);
      writer.emit(face + 4, i4, sbc1, i5 + 1, m, bc, cb);
      writer.emit(face + 5, i6, i7 + 1, sca1, ac, m, ca);
      writer.emit(face + 6, i2 + 1, i3, i4 + 1, m, ba, bc);
      writer.emit(face + 7, i8, sbc2, sca0, ca, cb, c);
      writer.emit(face + 8, i7, i5, i8 + 1, ca, m, cb);
      // Each vertex's outgoing half-edge is the last one listed above that leaves it.
      outgoing[m] = i5;
      if (rank_of_face[mesh.face(HalfEdgeMesh::twin(hab))] < f) {
        outgoing[ab] = i1;
        outgoing[ba] = i3;
      }
      if (rank_of_face[mesh.face(HalfEdgeMesh::twin(hbc))] < f) {
        outgoing[bc] = i4 + 1;
        outgoing[cb] = i8 + 1;
      }
      if (rank_of_face[mesh.face(HalfEdgeMesh::twin(hca))] < f) {
        outgoing[ca] = i7;
        outgoing[ac] = i6;
      }
    }
  });

  result.ran = true;
  result.vertices_added = 2 * std::size_t{edges} + faces;
  result.faces_after = faces_after;
  // §2.3: the original vertices keep their valence, every new one has valence 6.
  reserve_huge(valence, vertices_after + splits);
  valence.resize(vertices_after, kNewVertexValence);
  mesh = HalfEdgeMesh::assemble(std::move(out.positions), std::move(out.he_next), std::move(out.he_vertex),
                                std::move(out.he_face), std::move(out.v_halfedge), std::move(out.f_halfedge),
                                static_cast<Index>(vertices_after), static_cast<Index>(edges_after),
                                static_cast<Index>(faces_after));
  return result;
}

}  // namespace mesh567::optimized
