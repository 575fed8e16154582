#pragma once
//! Enhancement's length pass (ALGORITHM.md §5.5.0) on the optimized mesh: short edges collapsed, long ones
//! split, each by a compound operation that keeps every valence in 5..7. The rules without a mesh are
//! core/phases/length_rules.hpp's.

#include <cstdint>
#include <vector>

#include "core/numeric/surface_stars.hpp"
#include "core/phases/enhance.hpp"
#include "core/phases/inversion_check.hpp"
#include "core/phases/length_rules.hpp"
#include "optimized/half_edge_mesh.hpp"
#include "optimized/shape_cache.hpp"

namespace mesh567::optimized {

//! A change of connectivity made on enhancement's working copy, recorded so that the same changes can be
//! made on the caller's mesh (whose vertex numbering is the contract, §0.1).
struct TopologyChange {
  enum class Kind : std::uint8_t { kFlip, kCollapse, kSplit };
  Kind kind = Kind::kFlip;
  //! kFlip: the edge (a, b). kCollapse: a is removed into b. kSplit: the edge (a, b) is split.
  Index a = kInvalid;
  Index b = kInvalid;
  //! kCollapse: the spoke (b, c) flipped after it, c = kInvalid for none. kSplit: the link edge (c, d) of
  //! the new vertex flipped after it.
  Index c = kInvalid;
  Index d = kInvalid;
  //! kCollapse: b's new position. kSplit: the new vertex's.
  Vec3 position;
};

class LengthPass {
 public:
  //! `correspondence` and `role` have one entry per vertex slot of `mesh` and grow with its splits;
  //! `rigidity` is the input's feature threshold, which decides the crease edges of the mesh; `shapes` is
  //! read for the faces an operation replaces and kept up to date with the operations.
  LengthPass(HalfEdgeMesh& mesh, std::vector<VertexIndex>& correspondence, std::vector<LengthRole>& role,
             double rigidity, const numeric::SurfaceStars& stars, const std::vector<Vec3>& normals,
             InversionCheck& inversion, ShapeCache& shapes, const LengthTargets& targets,
             std::vector<TopologyChange>& changes);

  //! One pass: the collapses, then the splits; counts them in `result`.
  void run(EnhanceResult& result);

  //! The face slots a split gave to faces it kept as they were (HalfEdgeMesh::split_edge rebuilds an
  //! endpoint's star and reuses its slots) or made: the faces around its endpoint x and its new vertex.
  //! A collapse keeps every slot of a face it keeps.
  const std::vector<Index>& rebuilt_faces() const { return rebuilt_faces_; }

 private:
  struct Candidate {
    double length;
    Index x;
    Index y;
  };
  //! The edges that are short (`short_edges`) or long, in the pass's order.
  std::vector<Candidate> candidates(bool short_edges) const;
  double length(Index x, Index y) const;
  //! Whether the edge of h joins two feature vertices and is a crease edge of the mesh: the only case in
  //! which collapse_attempts and split_allowed ask.
  bool crease_between_features(Index h) const;
  //! The collapse of h's tail into its tip.
  bool try_collapse(Index h);
  bool try_split(Index h);
  PlacedVertex placed(Index v) const { return {mesh_.position(v), correspondence_[v]}; }
  //! The shape of the face of h at the current positions.
  double shape(Index h);
  //! Forgets the shapes of the faces around v.
  void forget_shapes_around(Index v);

  HalfEdgeMesh& mesh_;
  std::vector<VertexIndex>& correspondence_;
  std::vector<LengthRole>& role_;
  double rigidity_;
  const numeric::SurfaceStars& stars_;
  const std::vector<Vec3>& normals_;
  InversionCheck& inversion_;
  ShapeCache& shapes_;
  LengthTargets targets_;
  std::vector<TopologyChange>& changes_;
  std::vector<Index> rebuilt_faces_;
};

}  // namespace mesh567::optimized
