#pragma once
//! A mesh whose one inverted face only a repair flip (ALGORITHM.md 5.5.1) can remove: the input is
//! smooth, the mesh has the input's vertices at their input positions and its faces but for one edge
//! flipped across a reflex corner.

#include "core/triangle_soup.hpp"

namespace mesh567::verify {

struct FoldedQuad {
  //! generate::ellipsoid(8) with vertex a moved 60% of the way to its neighbour b, where a, b and the
  //! two vertices c, d opposite edge a-b all have valence 6: the quad a, c, b, d is reflex at a.
  TriangleSoup input;
  //! The input with edge a-b flipped into c-d: faces (d, b, c) and (c, a, d), the second facing into the
  //! surface; valences a, b 5 and c, d 7, so it is a 5-6-7 mesh.
  TriangleSoup mesh;
};

FoldedQuad folded_quad();

}  // namespace mesh567::verify
