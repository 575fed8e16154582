#pragma once
//! Closed meshes with tips (ALGORITHM.md §5.2: feature vertices with fewer than two crease edges), for the
//! tests of tips: a cone over a regular polygon with a flat bottom, whose apex, where the sides meet, has
//! no crease edge, or one when a rim vertex is pulled out into a spike (a crease line that ends at the
//! apex); and a finer mesh over a low cone whose apex's neighbours all lie to one side, which relaxation
//! pulls the apex towards.

#include <rapidcheck.h>

#include "core/triangle_soup.hpp"

namespace mesh567::verify {

//! The cone of apex A = (0, 0, height), vertex 0, over the polygon b_0 … b_{sides-1} (vertices 1 …
//! sides) at angles 2πk / sides on the unit circle in z = 0, closed by a fan around the bottom's centre
//! C = (0, 0, 0), vertex sides + 1; with `spike` > 0, b_0 is pulled out to (1 + spike, 0, 0). Faces face
//! out: (A, b_k, b_k+1) and (C, b_k+1, b_k). Seen from above, sides = 8 with a spike:
//!
//!              b2
//!        b3          b1
//!
//!      b4      A, C  -------------- b0      (the spike: the two sides on b0 meet at a sharp edge A-b0)
//!
//!        b5          b7
//!              b6
//!
//! With height 2 and 12 sides, at rigidity 0.15: A is a feature (opposite sides' normals have dot -0.62),
//! none of its edges is a crease edge (neighbouring sides 0.89) but A-b0 with a spike of 1 (-0.44); the
//! rim is a crease line (sides against the bottom -0.44), so b0 with a spike has three crease edges, the
//! other rim vertices two; C is no feature. Precondition: sides >= 5, height > 0, 0 <= spike <= 1 (the
//! polygon stays convex).
TriangleSoup cone(int sides, double height, double spike);

//! cone() with 5 to 16 sides, height 0.25 to 4 and a spike of none or 0.25 to 1, vertex and face order
//! shuffled: depending on the rigidity its apex is a tip with none or one crease edge, a corner or no
//! feature.
rc::Gen<TriangleSoup> cones();

//! An input and the feature threshold to analyse it at.
struct InputAtRigidity {
  TriangleSoup soup;
  double rigidity = 0.15;
};

//! Inputs with tips in most cases: cones() at rigidity 0.15, 0.5 or 0.9, or any_mesh() (rapidcheck size 15)
//! at 0.15, whose bipyramids and octahedra have tips and so have most of its closed meshes, at a few points
//! of their random edits.
rc::Gen<InputAtRigidity> inputs_with_tips();

//! A low cone and a finer mesh over it whose apex has all its neighbours to one side.
struct LopsidedCone {
  //! cone(8, 0.3, 0): at rigidity 0.9 (kRigidity) its apex, vertex 0, is a tip with no crease edge
  //! (opposite sides' normals have dot 0.81, neighbouring ones 0.97), the rim a crease line (the sides
  //! against the bottom -0.95), the bottom's centre no feature.
  TriangleSoup input;
  //! The input's vertices at their positions, and 8 more on its sides, m_k = vertex 10 + k, whose
  //! projections onto z = 0 are the regular octagon of radius 0.4 around the point `offset` from the
  //! apex's towards the middle of side (A, b_0, b_1): faces (A, m_k, m_k+1), (m_k, b_k, b_k+1),
  //! (m_k, b_k+1, m_k+1) and the input's bottom. No edge may flip (every vertex but A and C has valence 5).
  //! The target edge length of enhancement's length pass over it (ALGORITHM.md 5.5.0) is 0.647 (32 faces),
  //! so a tip's reach is 0.162; the apex's relaxed proposal moves it by about 0.95 * speed * offset.
  TriangleSoup mesh;
  static constexpr double kRigidity = 0.9;
};
LopsidedCone lopsided_cone(double offset);

}  // namespace mesh567::verify
