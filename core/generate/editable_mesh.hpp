#pragma once
//! A small, slow, obviously-correct editable closed triangle mesh for the generators: faces with
//! tombstones, a map from directed edge to face, and the three local operations (edge split, face split,
//! edge flip, edge collapse), each with its legality predicate beside it. Legality covers both topology
//! (the result stays a closed simplicial 2-manifold) and geometry (no face folds over or becomes a sliver),
//! so a mesh that starts valid and non-degenerate stays so.

#include <array>
#include <cstdint>
#include <random>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::generate {

//! How strict the geometric part of legality is. A face is acceptable when
//! 2·area ≥ min_quality · (longest edge)², and an edited face may turn by at most acos(min_normal_dot)
//! away from the face(s) it replaces. Across each of its edges, a new face's normal and its neighbour's
//! must have a dot product of at least min_crease_dot (no razor-thin creases, so the surface cannot fold
//! flat onto itself step by step). With keep_embedded, an edit whose new faces would cross any other face
//! (self_intersections.hpp) is illegal too; that costs O(F) per legality check.
struct EditLimits {
  double min_quality = 0.02;
  double min_normal_dot = 0.5;
  double min_crease_dot = -0.75;
  bool keep_embedded = true;
};

//! Where a collapse puts the surviving vertex.
enum class CollapsePlacement { midpoint, keep_first };

class EditableMesh {
 public:
  //! Precondition: `soup` is one closed, consistently oriented, simplicial 2-manifold (validate() clean)
  //! without unreferenced vertices. Throws std::logic_error when an edge is used twice in one direction.
  explicit EditableMesh(const TriangleSoup& soup, EditLimits limits = {});

  std::size_t live_vertex_count() const { return live_vertices_; }
  std::size_t live_face_count() const { return live_faces_; }

  //! A uniformly chosen live face, as its index.
  std::uint32_t random_face(std::mt19937_64& rng) const;
  //! The directed edge (u, v) at corner `corner` (0..2) of live face `f`.
  std::pair<VertexIndex, VertexIndex> edge_of(std::uint32_t f, int corner) const;
  //! Face indices run over 0..face_slot_count()-1, dead ones included; new faces get the highest indices.
  std::uint32_t face_slot_count() const { return static_cast<std::uint32_t>(faces_.size()); }
  bool face_alive(std::uint32_t f) const { return alive_[f]; }
  const Triangle& face(std::uint32_t f) const { return faces_[f]; }

  //! Neighbours of `v` in counter-clockwise order.
  std::vector<VertexIndex> one_ring(VertexIndex v) const;
  bool has_edge(VertexIndex u, VertexIndex v) const;
  //! The face holding directed edge u→v; throws std::logic_error when there is none.
  std::uint32_t face_of(VertexIndex u, VertexIndex v) const;
  bool vertex_alive(VertexIndex v) const { return vertex_alive_[v]; }

  //! Splitting an edge at its midpoint never changes topology; only the new faces' quality can fail.
  bool can_split_edge(VertexIndex u, VertexIndex v) const;
  //! Adds a valence-4 vertex at the midpoint of edge (u, v). Returns it.
  VertexIndex split_edge(VertexIndex u, VertexIndex v);

  bool can_split_face(std::uint32_t f) const;
  //! Adds a valence-3 vertex at the centroid of face f (1-to-3 split). Returns it.
  VertexIndex split_face(std::uint32_t f);

  //! Legal when the new diagonal is not already an edge, the two faces are nearly coplanar and the new
  //! faces are not slivers and do not fold.
  bool can_flip(VertexIndex u, VertexIndex v) const;
  void flip(VertexIndex u, VertexIndex v);

  //! Legal when the link condition holds (u and v share exactly the two opposite vertices), more than four
  //! vertices remain, and no face around u or v folds or becomes a sliver at the new position.
  bool can_collapse(VertexIndex u, VertexIndex v, CollapsePlacement placement) const;
  //! Removes v, moving u to the placement.
  void collapse(VertexIndex u, VertexIndex v, CollapsePlacement placement);

  //! The live mesh, vertices renumbered in ascending order of their current index.
  TriangleSoup to_soup() const;

 private:
  static std::uint64_t key(VertexIndex u, VertexIndex v) { return (std::uint64_t{u} << 32) | v; }
  //! The corner of face f opposite to directed edge u→v.
  VertexIndex apex(std::uint32_t f, VertexIndex u, VertexIndex v) const;
  //! Live faces around v, counter-clockwise.
  std::vector<std::uint32_t> faces_around(VertexIndex v) const;
  //! Whether a face with corners p is no sliver and turns by at most acos(min_normal_dot) from
  //! expected_normal (any length).
  bool acceptable(const std::array<Vec3, 3>& p, const Vec3& expected_normal) const;
  //! Twice the area times the unit normal.
  Vec3 normal_of(const Triangle& t) const;
  //! Whether faces `created` (vertex `moved`, possibly not yet in the mesh, placed at moved_to), replacing
  //! faces `replaced`, would form too sharp a crease with a neighbour or cross each other or a live face.
  bool spoils_surface(const std::vector<Triangle>& created, std::vector<std::uint32_t> replaced, VertexIndex moved,
                   const Vec3& moved_to) const;

  void remove_face(std::uint32_t f);
  std::uint32_t add_face(const Triangle& t);
  VertexIndex add_vertex(const Vec3& p);

  EditLimits limits_;
  std::vector<Vec3> positions_;
  std::vector<bool> vertex_alive_;
  std::vector<std::uint32_t> vertex_face_;
  std::vector<Triangle> faces_;
  std::vector<bool> alive_;
  std::unordered_map<std::uint64_t, std::uint32_t> halfedge_face_;
  std::size_t live_vertices_ = 0;
  std::size_t live_faces_ = 0;
};

}  // namespace mesh567::generate
