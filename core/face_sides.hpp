#pragma once
//! The sides of a soup's faces, sorted so that the faces sharing an undirected edge are adjacent: the one
//! O(F log F) pass that validation and statistics build on.

#include <cstdint>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567 {

struct FaceSide {
  VertexIndex low = 0;   //!< the smaller endpoint
  VertexIndex high = 0;  //!< the larger endpoint
  std::uint32_t face = 0;
  bool forward = false;  //!< whether the face runs low → high along this side

  friend bool operator==(const FaceSide&, const FaceSide&) = default;
};

//! Whether every index of t is below vertex_count and the three are distinct.
bool well_formed(const Triangle& t, std::size_t vertex_count);

//! The three sides of every well-formed face, sorted by (low, high, face). Malformed faces are skipped.
//! O(F log F).
std::vector<FaceSide> sorted_face_sides(const TriangleSoup& soup);

}  // namespace mesh567
