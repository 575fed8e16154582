#pragma once
//! A mesh whose one cap (ALGORITHM.md 0.3) only a cap flip (5.5.1) can take out: rule 4 refuses its
//! edge because the cap stands up out of the surface, while the two faces the flip makes lie close to
//! the face on the other side of the edge.

#include "core/triangle_soup.hpp"

namespace mesh567::verify {

//! The flatness threshold the cap was measured against: the cap flip's tests pass at it with a margin of
//! at least 0.05 in standing_cap(false) and one of them fails by as much in standing_cap(true).
inline constexpr double kStandingCapFlatness = 0.82;

struct StandingCap {
  //! Closed, valid and 5-6-7; its own input surface (every vertex on it).
  TriangleSoup mesh;
  //! The edge (x, y) with faces (x, y, o1), the cap at o1, and (y, x, o2).
  VertexIndex x = 0, y = 0, o1 = 0, o2 = 0;
};

//! The icosahedron split once 1-to-4, projected onto the unit sphere (42 vertices: the 12 of valence 5,
//! the 30 edge midpoints of valence 6), with o1, a valence-5 vertex, moved off the sphere next to the
//! opposite edge (x, y) of one of its faces: the face's angle at o1 becomes 150 degrees, and it is
//! turned about (x, y) until it stands 110 degrees out of the plane of the face (y, x, o2) across the
//! edge (the centre face of the same icosahedron face; x, y and o2 are midpoints, of valence 6).
//! `squat` also moves o2 towards (x, y) within that plane, until its angle is 135 degrees (no cap): the
//! faces a flip of (x, y) would make then stand too steep against (y, x, o2).
StandingCap standing_cap(bool squat);

}  // namespace mesh567::verify
