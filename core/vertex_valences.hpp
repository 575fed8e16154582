#pragma once
//! Each vertex's valence: how many distinct neighbours it has along the edges of well-formed faces.

#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567 {

//! One count per position (0 for an unreferenced vertex), as compute_stats counts them. O(F log F).
std::vector<int> vertex_valences(const TriangleSoup& soup);

}  // namespace mesh567
