#pragma once
//! Welding: one vertex per distinct position, as an STL file (which repeats every corner) needs before it
//! describes a surface.

#include <cstdint>

#include "core/triangle_soup.hpp"

namespace mesh567 {

struct WeldResult {
  std::uint64_t vertices_merged = 0;  //!< vertices removed because an earlier one has the same position
  std::uint64_t faces_dropped = 0;    //!< triangles removed because two of their corners became one vertex
};

//! Merges vertices whose positions are exactly equal (0.0 and -0.0 count as equal; positions compare by
//! value, bit patterns for NaN). The kept vertices are the first occurrences, in their original order;
//! each keeps its colour. Triangles are remapped in order; those with two equal corners after remapping are
//! dropped (so are triangles that had two equal corners to begin with). Deterministic. Throws
//! std::invalid_argument, changing nothing, when an index is out of range or colors is neither empty nor
//! one per vertex. O(n log n) for n vertices, O(n) extra memory.
WeldResult weld_coincident_vertices(TriangleSoup& soup);

}  // namespace mesh567
