#pragma once
//! A rigorous floor under a computed quadric error: how far below zero `evaluate` (quadric.hpp) can round
//! for a sum of face quadrics, at any point inside a box. Mathematically a sum of plane quadrics is a sum
//! of squares and never negative, but its stored entries carry the rounding of every product and sum
//! that built them, and evaluating it rounds again, so the computed error of a (nearly) flat patch is
//! often a tiny negative number. Decimation's optimized queue ranks an edge it has not re-evaluated yet
//! by a lower bound on its cost (ALGORITHM.md §4.4); this floor is what makes that bound a bound.
//!
//! The slack T of a quadric bounds E + 34u·M, with E the largest absolute difference between a stored
//! entry and the exact sum of its face quadrics' exact entries (built from the same double normals and
//! offsets), M the largest absolute entry and u = 2^-53. Then for every p with |p.x|, |p.y|, |p.z| <= R,
//! evaluate(Q_a + Q_b, p) >= -floor_of_sum(T_a, T_b, R). Every bound below keeps at least a factor 2
//! over the error analysis, so the rounding of the bounds themselves is covered.

#include <cstddef>

#include "core/numeric/quadric.hpp"

namespace mesh567::numeric {

//! The largest absolute entry of q.
double max_abs_entry(const Quadric& q);

//! The slack of a vertex quadric summed (in any order, from the zero quadric) from face quadrics whose
//! largest absolute entries add up to `face_entries` (Σ max_abs_entry(q_f)): 64u · face_entries.
double summed_slack(double face_entries);

//! The slack of merged = Q_a + Q_b (entry by entry, as computed) from the slacks of Q_a and Q_b:
//! (T_a + T_b)(1 + 4u) + 36u · max_abs_entry(merged).
double merged_slack(double slack_a, double slack_b, const Quadric& merged);

//! A bound F >= 0 with evaluate(Q_a + Q_b, p) >= -F for every p whose coordinates are at most R in
//! absolute value, Q_a and Q_b of slacks T_a and T_b: 64 (1 + R)^2 (T_a + T_b). Inline: decimation
//! computes it for every edge an operation touches.
// Q(p) = Σ_i w_i e_i m_i(p) over the ten entries e_i, weights w_i (1 on the diagonal and for ww, 2
// elsewhere: Σ w_i = 16) and monomials m_i (x², xy, ..., x, ..., 1), each |m_i| <= (1 + R)². With the
// exact entries the sum is a sum of squares, >= 0; the stored entries move it by at most 16(1 + R)²·E.
// evaluate() rounds each term (3 products) and 9 sums: at most 13u·Σ|terms| <= 13u·16(1 + R)²·M. Hence
// evaluate >= -16(1 + R)²(E + 13u·M) for the sum's E and M, and E_sum + 13u·M_sum <= 2(T_a + T_b) as in
// merged_slack; 64 instead of 32 covers this computation's rounding.
inline double floor_of_sum(double slack_a, double slack_b, double coordinate_bound) {
  const double reach = 1.0 + coordinate_bound;
  return 64.0 * (reach * reach) * (slack_a + slack_b);
}

}  // namespace mesh567::numeric
