#pragma once
//! The two zero-error refinement patterns of low-valence removal (ALGORITHM.md §1.1), read from the
//! project's pattern file reference/patterns/low_valence_patterns.json, embedded at build time.
//!
//! Local numbering: 0 is the centre v, 1..n the link x_0..x_{n-1} in orientation order (sector s is the
//! face (v, x_s, x_{s+1 mod n})), n + 1 + i is new point i in file order, which is the creation order.

#include <array>
#include <vector>

#include "core/exact_rational.hpp"

namespace mesh567::optimized {

struct PatternPoint {
  int sector = 0;
  //! Exact barycentric coordinates over (v, x_s, x_{s+1}); a spoke point on v-x_s at t is (1 - t, t, 0).
  std::array<Rational, 3> bary;
};

struct Pattern {
  int n = 0;  //!< the centre's valence before
  std::vector<PatternPoint> points;
  //! Faces in local numbering, oriented like (v, x_0, x_1), and the sector each lies in.
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangle_sector;
};

//! v3_k111_new11_v5 and v4_k0111_new13_v7 (ALGORITHM.md §1.1). Throws std::logic_error when the embedded
//! file lacks them or is malformed (a build defect, not an input error).
const Pattern& valence3_pattern();
const Pattern& valence4_pattern();

}  // namespace mesh567::optimized
