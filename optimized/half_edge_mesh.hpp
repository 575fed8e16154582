#pragma once
//! The optimized pipeline's mesh: a closed triangle mesh as flat index arrays (geometry-central, pmp).
//!
//! Half-edge h and its twin h ^ 1 form edge h >> 1, so a twin can never fall out of sync. Every face is a
//! triangle, every half-edge has a face (the mesh is closed). Deleted elements are tombstones (a vertex,
//! face or edge whose anchor is kInvalid) until compact(). Vertex numbering is the contract with the
//! reference (ALGORITHM.md §0.1): soup vertex i is vertex i, new vertices are appended.
//!
//! Every mutation has its legality predicate beside it and asserts it; builds with MESH567_CHECKS
//! (optimized/check.hpp) also run validate() after mutations and throw std::logic_error on the first
//! broken invariant.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/triangle_soup.hpp"
#include "optimized/uninitialized_allocator.hpp"

namespace mesh567::optimized {

using Index = std::uint32_t;
inline constexpr Index kInvalid = ~Index{0};

//! The mesh's index arrays; resize() leaves new entries uninitialized (callers write them).
using IndexArray = UninitializedVector<Index>;

//! Where compact() moved every element: old index -> new index, kInvalid for a deleted one.
struct Compaction {
  std::vector<Index> vertices;
  std::vector<Index> edges;
  std::vector<Index> faces;
};

class HalfEdgeMesh {
 public:
  HalfEdgeMesh() = default;

  //! Builds the mesh of a soup that mesh567::validate() accepts and that has no unreferenced vertex.
  //! Throws std::invalid_argument when a directed edge has no twin or is used twice, a vertex is
  //! isolated or pinched (two fans), or an index is out of range. O(V + F).
  static HalfEdgeMesh from_soup(const TriangleSoup& soup);

  //! The live vertices in ascending index (renumbered densely) and every live face rotated to start at
  //! its smallest vertex, faces sorted lexicographically: the reference's to_soup. O(V + F).
  TriangleSoup to_soup() const;

  // ---- sizes -----------------------------------------------------------------------------------------
  Index vertex_slots() const { return static_cast<Index>(v_halfedge_.size()); }
  Index halfedge_slots() const { return static_cast<Index>(he_next_.size()); }
  Index edge_slots() const { return halfedge_slots() / 2; }
  Index face_slots() const { return static_cast<Index>(f_halfedge_.size()); }
  Index live_vertices() const { return live_vertices_; }
  Index live_faces() const { return live_faces_; }
  Index live_edges() const { return live_edges_; }

  // ---- navigation (no checks: indices must be live) --------------------------------------------------
  static Index twin(Index h) { return h ^ 1U; }
  static Index edge(Index h) { return h >> 1U; }
  static Index edge_halfedge(Index e) { return e << 1U; }
  Index next(Index h) const { return he_next_[h]; }
  Index prev(Index h) const { return he_next_[he_next_[h]]; }
  //! The vertex h points to.
  Index tip(Index h) const { return he_vertex_[h]; }
  //! The vertex h leaves.
  Index tail(Index h) const { return he_vertex_[h ^ 1U]; }
  Index face(Index h) const { return he_face_[h]; }
  //! The third corner of h's face.
  Index opposite(Index h) const { return he_vertex_[he_next_[h]]; }
  //! An outgoing half-edge of v.
  Index out(Index v) const { return v_halfedge_[v]; }
  //! The next outgoing half-edge around h's tail in orientation (counter-clockwise) order: if h is
  //! v -> x_i, the result is v -> x_{i+1}, where (v, x_i, x_{i+1}) is h's face.
  Index rotate(Index h) const { return prev(h) ^ 1U; }
  //! rotate's inverse, clockwise: if h is v -> x_i, the result is v -> x_{i-1}. One load (next of the
  //! twin) where rotate makes two dependent ones, for walks whose direction does not matter.
  Index rotate_back(Index h) const { return he_next_[h ^ 1U]; }
  Index face_halfedge(Index f) const { return f_halfedge_[f]; }

  bool vertex_live(Index v) const { return v_halfedge_[v] != kInvalid; }
  bool face_live(Index f) const { return f_halfedge_[f] != kInvalid; }
  bool edge_live(Index e) const { return he_face_[2 * e] != kInvalid; }

  const Vec3& position(Index v) const { return positions_[v]; }
  void set_position(Index v, const Vec3& p) { positions_[v] = p; }
  const std::vector<Vec3>& positions() const { return positions_; }

  //! Number of distinct neighbours (on a simplicial mesh, the outgoing half-edges). O(valence).
  Index valence(Index v) const;
  //! valence(v) for every vertex slot (0 for a dead one), in one sequential pass over the half-edges
  //! instead of a walk around each vertex. O(V + E).
  std::vector<Index> valences() const;
  //! The half-edge a -> b, or kInvalid when a and b are not adjacent. O(valence(a)).
  Index find_halfedge(Index a, Index b) const;

  //! Makes room for this many more vertices, edges and faces, so that the mutations that follow do not
  //! reallocate (and copy) the arrays of a large mesh several times over.
  void reserve_more(std::size_t vertices, std::size_t edges, std::size_t faces);

  //! Appends an isolated vertex; it must be given faces by the next mutation (split_vertex,
  //! replace_star) before validate() holds again.
  Index add_vertex(const Vec3& p);

  // ---- edge flip -------------------------------------------------------------------------------------
  //! Whether flipping edge e (faces (x, y, o1), (y, x, o2)) to o1-o2 keeps the mesh simplicial: o1 and
  //! o2 are not adjacent yet and x and y keep valence >= 3.
  bool can_flip(Index e) const;
  //! Replaces faces (x, y, o1), (y, x, o2) by (o1, x, o2) and (o2, y, o1); the edge keeps its index,
  //! its even half-edge now runs o2 -> o1. Precondition: can_flip(e). O(1).
  void flip(Index e);

  // ---- edge collapse ---------------------------------------------------------------------------------
  //! The link condition for collapsing h (r -> s): r and s have exactly the two common neighbours of
  //! their shared faces, and the merged vertex and both of those keep valence >= 3.
  bool can_collapse(Index h) const;
  //! Merges tail(h) into tip(h): the two faces on h and the edges r-s, r-o1, r-o2 are deleted, every
  //! other face of r gets s in its place; s keeps its position. Precondition: can_collapse(h). O(valence).
  void collapse(Index h);

  // ---- vertex split ----------------------------------------------------------------------------------
  //! Whether split_vertex(first, last) is legal: both leave the same vertex p, they differ, and at least
  //! two faces lie between them counter-clockwise (so p keeps valence >= 3).
  bool can_split_vertex(Index first, Index last) const;
  //! The sectors between first (p -> A_0) and last (p -> A_m), counter-clockwise, move to a new vertex u
  //! at p's position: faces (p, A_j, A_j+1) become (u, A_j, A_j+1) and the faces (p, A_0, u), (p, u, A_m)
  //! are added. u has valence m + 2, p loses m - 1 and gains u; A_0 and A_m gain u. Returns u.
  //! Precondition: can_split_vertex(first, last). O(m).
  Index split_vertex(Index first, Index last);

  // ---- edge split ------------------------------------------------------------------------------------
  //! Splits the edge of h (x -> y, faces (x, y, c) and (y, x, d)) at a new vertex n at p: the faces become
  //! (x, n, c), (n, y, c), (y, n, d), (n, x, d). Returns n, appended. O(valence(x)).
  Index split_edge(Index h, const Vec3& p);

  // ---- star replacement ------------------------------------------------------------------------------
  //! Whether replace_star(link_start, triangles) is legal, v = tail(link_start): the triangles form a disk
  //! (V - E + F = 1 over inner vertices and edges) whose boundary is the link of v walked from
  //! tip(link_start) (each link edge x_i -> x_i+1 used once, forwards), each inner edge is used once in
  //! each direction, no triangle repeats a vertex, every vertex is v, a link vertex or an isolated one,
  //! v is used, and no chord between two link vertices exists outside the star.
  bool can_replace_star(Index link_start, std::span<const Triangle> triangles) const;
  //! Deletes the faces and spokes of the star of v = tail(link_start) and fills its link with
  //! `triangles` (vertex triples oriented like the star's faces). Precondition: can_replace_star(...).
  //! Returns the new faces' indices, in the order of `triangles`. O(size of the pattern).
  std::vector<Index> replace_star(Index link_start, std::span<const Triangle> triangles);

  // ---- bulk ------------------------------------------------------------------------------------------
  //! Drops every tombstone, keeping the relative order of live vertices, edges and faces; returns the
  //! old -> new maps. Never called inside a mutation loop.
  Compaction compact();

  //! Checks every reference: array sizes, next(next(next(h))) == h, faces and vertices of half-edges
  //! live and consistent, every vertex's outgoing fan one closed cycle of at least three edges (a disk),
  //! no two edges between the same vertices, no face repeating a vertex, and the live counts. Returns
  //! the first problem found, empty when the mesh is valid. O(V + F).
  std::string validate() const;

  //! Direct access for phases that build a whole mesh at once (subdivision): the arrays must satisfy
  //! validate() when `assemble` returns.
  static HalfEdgeMesh assemble(std::vector<Vec3> positions, IndexArray he_next, IndexArray he_vertex,
                               IndexArray he_face, IndexArray v_halfedge, IndexArray f_halfedge);
  //! The same, for a caller that knows the live counts (no pass over the arrays to count them).
  static HalfEdgeMesh assemble(std::vector<Vec3> positions, IndexArray he_next, IndexArray he_vertex,
                               IndexArray he_face, IndexArray v_halfedge, IndexArray f_halfedge, Index live_vertices,
                               Index live_edges, Index live_faces);

 private:
  //! Half-edge arrays up to this size are validated after every mutation in checked builds.
  static constexpr std::size_t kCheckEveryMutationUpTo = std::size_t{1} << 14;
  void check_after_mutation(const char* what);
  //! validate() in checked builds, throwing std::logic_error naming `what` on a problem.
  void check_whole(const char* what) const;
  Index new_edge();
  Index new_face();

  std::vector<Vec3> positions_;
  IndexArray he_next_;
  IndexArray he_vertex_;
  IndexArray he_face_;
  IndexArray v_halfedge_;
  IndexArray f_halfedge_;
  Index live_vertices_ = 0;
  Index live_edges_ = 0;
  Index live_faces_ = 0;
  //! Mutations so far, for the spacing of checked builds' validations.
  std::uint64_t mutations_ = 0;
};

}  // namespace mesh567::optimized
