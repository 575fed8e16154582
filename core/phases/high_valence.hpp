#pragma once
//! Phase 3's options and report (ALGORITHM.md §3), one definition for both implementations.

#include <cstddef>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567 {

struct HighValenceOptions {
  //! Weight of a new vertex's own position in the relaxation u ← (α·u + Σ neighbours) / (α + deg u).
  double alpha = 50.0;
  //! Jacobi iterations per pivot: the larger of this and ceil(k / 2) for the pivot's k new vertices.
  int relaxation_iterations = 0;
  //! r: a pivot whose star has two sectors with unit normals of dot < r may start its arcs elsewhere (§3.5).
  double rigidity = 0.15;
};

struct PivotSplit {
  VertexIndex pivot = 0;
  int input_valence = 0;                  //!< h > 7
  std::vector<VertexIndex> new_vertices;  //!< floor((h − 2) / 3) − 1 of them, in creation order
  std::size_t arc_start = 0;              //!< s: the first arc starts at ring[s], from its smallest index (§3.5)

  friend bool operator==(const PivotSplit&, const PivotSplit&) = default;
};

struct HighValenceResult {
  std::vector<PivotSplit> pivots;  //!< in visit order (ascending pivot index)
  std::size_t vertices_added = 0;
  std::size_t faces_after = 0;

  friend bool operator==(const HighValenceResult&, const HighValenceResult&) = default;
};

}  // namespace mesh567
