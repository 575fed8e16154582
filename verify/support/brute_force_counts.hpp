#pragma once
//! Deliberately naive, independent counterparts of validate() and compute_stats() for the tests: ordered
//! sets and maps instead of sorted side lists, label propagation instead of union-find. Slow (about
//! O(F · diameter)); only for generated meshes of a few thousand faces.

#include <map>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::verify {

struct BruteForceComponent {
  long vertices = 0;
  long edges = 0;
  long faces = 0;
  long euler_characteristic() const { return vertices - edges + faces; }
};

struct BruteForceCounts {
  long referenced_vertices = 0;
  long edges = 0;
  long faces = 0;
  //! Connected by shared vertices, in order of their smallest face index.
  std::vector<BruteForceComponent> components;
  //! Number of distinct neighbours -> how many referenced vertices have it.
  std::map<int, int> valence_histogram;
};

//! Precondition: every face index is in range.
BruteForceCounts brute_force_counts(const TriangleSoup& soup);

//! Indices in range, no repeated vertex in a face, no two faces on one vertex set, every directed edge used
//! once and its twin once, and around every vertex the faces form one closed fan of at least three.
bool brute_force_is_closed_oriented_manifold(const TriangleSoup& soup);

//! The signed enclosed volume of each component (same order as brute_force_counts().components).
std::vector<double> brute_force_component_volumes(const TriangleSoup& soup);

}  // namespace mesh567::verify
