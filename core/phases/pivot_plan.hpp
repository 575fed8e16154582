#pragma once
//! Where a pivot's splits start and where their new vertices go (ALGORITHM.md §3.4, §3.5), computed once
//! for both implementations from the pivot's star before its first split.

#include <cstddef>
#include <span>
#include <vector>

#include "core/phases/high_valence.hpp"
#include "core/triangle_soup.hpp"
#include "core/vec3.hpp"

namespace mesh567 {

struct PivotPlan {
  //! s: the first arc starts at ring[s] (ring read from its smallest index).
  std::size_t arc_start = 0;
  //! The new vertices' positions, in creation order.
  std::vector<Vec3> new_positions;
};

//! `ring_indices` and `ring` are the pivot's ring in orientation order from its smallest index, L > 7.
PivotPlan plan_pivot(VertexIndex pivot_index, const Vec3& pivot, std::span<const VertexIndex> ring_indices,
                     std::span<const Vec3> ring, const HighValenceOptions& options);

}  // namespace mesh567
