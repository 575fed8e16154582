#pragma once
//! The zero-error refinement patterns of low-valence removal (ALGORITHM.md §1.1), parsed once for both
//! implementations from the project's copy core/patterns/low_valence_patterns.json (embedded at build
//! time, provenance inside the file).
//!
//! Local vertex numbering of a pattern with n link vertices: 0 is the centre v, 1..n are the link
//! vertices x_0..x_{n-1} in the mesh's orientation order (sector s is the face (v, x_s, x_{s+1 mod n})),
//! and n + 1 + i is new point i, in the order the file lists them (which is their creation order).

#include <array>
#include <string>
#include <vector>

#include "core/exact_rational.hpp"

namespace mesh567 {

struct PatternPoint {
  //! The sector the point lies in (for a spoke point on v–x_s: sector s, with bary[2] == 0).
  int sector = 0;
  //! Exact barycentric coordinates over the sector's corners (v, x_s, x_{s+1}); they sum to 1.
  std::array<Rational, 3> bary;
  bool on_spoke = false;
  //! The valence the file declares for this point once the pattern is applied.
  int declared_valence = 0;
};

struct LowValencePattern {
  std::string name;
  int n = 0;                      //!< valence of the centre it replaces (3 or 4)
  int declared_v_valence = 0;     //!< the centre's declared valence afterwards
  std::vector<int> declared_gains;  //!< per link position x_0..x_{n-1}
  std::vector<PatternPoint> points;
  //! Faces in local numbering, oriented like (v, x_0, x_1); triangle_sector[i] is the sector face i lies in.
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangle_sector;
  //! The order in which the faces are added to the emptied star: each face, when added, meets the
  //! still-open hole in one edge and a vertex not yet on it, or in two consecutive edges, or (the last)
  //! in all three, so the hole stays one disk and every intermediate mesh is manifold.
  std::vector<int> insertion_order;

  int vertex_count() const { return n + 1 + static_cast<int>(points.size()); }
};

//! v3_k111_new11_v5 (link gains 1,1,1; the centre ends at valence 5).
const LowValencePattern& valence3_pattern();
//! v4_k0111_new13_v7 (link gains 0,1,1,1 for x_0..x_3; the centre ends at valence 7).
//! Both throw std::logic_error when the embedded file lacks the pattern or is malformed (a build defect,
//! not an input error).
const LowValencePattern& valence4_pattern();

}  // namespace mesh567
