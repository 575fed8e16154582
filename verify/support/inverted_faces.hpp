#pragma once
//! Issue #11's inverted faces counted by brute force (no hierarchy): what ALGORITHM.md §5.6 promises
//! enhancement never increases, measured independently of core/metrics.

#include <cstddef>

#include "core/triangle_soup.hpp"

namespace mesh567::verify {

//! The faces of `mesh` whose area vector has a negative dot product with that of the triangle of
//! `surface` nearest to the face's centroid (every triangle scanned, the smallest squared distance of the
//! kernel's closest point, then the smallest sorted corner triple, then the smallest index); corners in
//! canonical order. O(F · F'): small meshes.
std::size_t inverted_faces_by_brute_force(const TriangleSoup& mesh, const TriangleSoup& surface);

}  // namespace mesh567::verify
