#pragma once
//! Phase 5 (ALGORITHM.md §5) on the flat-array mesh: tangential Laplacian relaxation with
//! back-projection onto the input surface under an orientation guard, feature vertices fixed. Same positions as
//! reference::enhance, bit for bit; connectivity never changes.

#include <cstddef>
#include <vector>

#include "core/feature_vertices.hpp"
#include "core/triangle_soup.hpp"
#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {

struct EnhanceOptions {
  double speed = 0.1;   //!< fraction of the way to the neighbours' centroid, in the input's tangent plane
  int iterations = 10;  //!< relax-then-project iterations
  double rigidity = 0.15;  //!< feature threshold on the dot product of two incident unit face normals
  //! Threads for the first correspondences (§5.4) and each iteration's proposals (§5.5), which are split
  //! into contiguous vertex ranges; 0 means std::thread::hardware_concurrency(). The acceptance pass
  //! stays sequential, so the result does not depend on the thread count.
  unsigned threads = 0;
};

struct EnhanceResult {
  std::size_t iterations = 0;
  std::size_t fixed_vertices = 0;  //!< live vertices held fixed as input features
  //! (vertex, iteration) pairs in which the guard refused both the proposal and the projection of
  //! the vertex's current position, so that it stayed where it was.
  std::size_t rejected_moves = 0;
};

//! Relaxes and back-projects every live non-feature vertex of `mesh` onto `input_surface` (§5.3-5.5):
//! each iteration proposes every move from the positions at its start, then accepts them in ascending
//! vertex index under the guard (no face around the vertex may become degenerate, nor an upright one —
//! facing along its corners' input vertex normals — reversed), falling back to the projection of the
//! vertex's current position, or to no move. The number of reversed faces never increases.
//! Throws std::invalid_argument when the input surface fails mesh567::validate(), a feature vertex is
//! not at its input position, speed or rigidity is not finite or iterations is negative.
//! O(V log V) for the first correspondences, then O(V) per iteration.
EnhanceResult enhance(HalfEdgeMesh& mesh, const TriangleSoup& input_surface, const EnhanceOptions& options = {});

}  // namespace mesh567::optimized
