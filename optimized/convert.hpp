#pragma once
//! Phases 1-3 in order (ALGORITHM.md §1-3) on the flat-array mesh: any closed mesh to a 5-6-7 mesh with
//! the same topology. Same result as reference::convert_to_567.

#include "optimized/half_edge_mesh.hpp"
#include "optimized/high_valence.hpp"
#include "optimized/low_valence.hpp"
#include "optimized/subdivide.hpp"

namespace mesh567::optimized {

struct ConvertOptions {
  SubdivideOptions subdivide;
  HighValenceOptions high_valence;
};

struct ConversionResult {
  LowValenceResult low_valence;
  SubdivideResult subdivide;
  HighValenceResult high_valence;
};

//! remove_low_valence, subdivide_1_to_9, remove_high_valence. Afterwards every vertex has valence 5, 6
//! or 7 and the Euler characteristic is unchanged. Same preconditions and exceptions as the phases.
ConversionResult convert_to_567(HalfEdgeMesh& mesh, const ConvertOptions& options = {});

}  // namespace mesh567::optimized
