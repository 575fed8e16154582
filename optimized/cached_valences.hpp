#pragma once
//! Decimation's checking-mode test of its valence cache (ALGORITHM.md §4.8): the optimized decimator keeps
//! every vertex's valence in an array and updates it by the rules of each collapse and flip instead of
//! walking the mesh, so checking mode compares the cache with the mesh after every operation.

#include <cstdint>
#include <string>
#include <vector>

#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {

//! The first live vertex v (ascending) whose valence in `mesh` differs from cached[v] or lies outside
//! 5..7, described ("vertex 12 has valence 6, cached 5"); empty when there is none. Precondition:
//! cached.size() >= mesh.vertex_slots().
std::string cached_valence_problem(const HalfEdgeMesh& mesh, const std::vector<std::uint8_t>& cached);

}  // namespace mesh567::optimized
