#pragma once
//! ALGORITHM.md §5.2's classification of input vertices found again from the face lists alone, for the
//! tests: features by comparing every pair of a vertex's faces, crease edges by pairing up each edge's two
//! faces in a map (core/ pairs them from a sorted side list and only between features), and from the
//! number of crease edges at a vertex its role: crease vertex (two), tip (a feature with fewer), corner (a
//! feature with three or more, held fixed). Slow (the pairs of faces at a vertex); generated meshes only.

#include <optional>
#include <set>
#include <vector>

#include "core/crease_vertices.hpp"
#include "core/phases/length_rules.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567::verify {

struct BruteForceCreases {
  //! Per input vertex: two distinct faces incident to it have unit normals (canonical corners) with a
  //! dot product below the rigidity.
  std::vector<bool> features;
  //! Per input vertex, the other ends of its crease edges: the edges whose two faces' unit normals have a
  //! dot product below the rigidity.
  std::vector<std::set<VertexIndex>> crease_neighbours;

  //! Input vertex v is a crease vertex, a tip or a corner (false for a vertex past the input's).
  bool crease(VertexIndex v) const { return v < features.size() && crease_neighbours[v].size() == 2; }
  bool tip(VertexIndex v) const { return v < features.size() && features[v] && crease_neighbours[v].size() < 2; }
  bool corner(VertexIndex v) const { return v < features.size() && crease_neighbours[v].size() >= 3; }
  //! crease_analysis's `creases`: the two crease ends of each crease vertex, ascending.
  std::vector<std::optional<CreaseEnds>> creases() const;
  //! crease_analysis's `tips`.
  std::vector<bool> tips() const;
  //! The length pass's role of pipeline vertex v (§5.5.0 "Roles"): a vertex past the input's (a split's),
  //! one that is no feature and a tip are free.
  LengthRole length_role(VertexIndex v) const;
};

BruteForceCreases brute_force_creases(const TriangleSoup& soup, double rigidity);

}  // namespace mesh567::verify
