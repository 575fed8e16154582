#pragma once
//! Decimation's rules that need no mesh (ALGORITHM.md §4.1, §4.3, §4.4, §4.6), written once for the
//! reference and the optimized implementations: what stays in each is traversal and mutation. A rule
//! coded identically on both sides would be invisible to the differential tests; here each has its own
//! known-answer tests (verify/core/decimation_rules_test.cpp).

#include <cmath>
#include <cstddef>
#include <optional>
#include <span>

#include "core/numeric/quadric.hpp"
#include "core/phases/decimate.hpp"
#include "core/phases/valence_deviation.hpp"
#include "core/vec3.hpp"

namespace mesh567 {

//! Throws std::invalid_argument unless flip_flatness is finite, length_weight and slide_tolerance are
//! finite and >= 0, and regularity_weight is at most kMaxRegularityWeight (§4.1).
void check_decimate_options(const DecimateOptions& options);

//! §4.3 rules 1-2 from the valences of the endpoints (da, db) and of the opposite vertices (du1, du2):
//! da + db - 4 in 5..7, du1 >= 6 and du2 >= 6.
//! Inline: it runs for every edge an operation touches.
inline bool collapse_valences_allowed(unsigned da, unsigned db, unsigned du1, unsigned du2) {
  const unsigned merged = da + db - 4;
  return merged >= 5 && merged <= 7 && du1 >= 6 && du2 >= 6;
}

//! §4.3 rule 3's crease slide test for an edge between two pinned vertices at pa and pb, q = Q_a + Q_b:
//! tolerance > 0 and min(Q(pa), Q(pb)) <= tolerance * |pb - pa|².
bool crease_slides(const numeric::Quadric& q, const Vec3& pa, const Vec3& pb, double tolerance);

//! §4.3: whether a slide between two pinned endpoints lands on b (Q(pb) < Q(pa)); otherwise on a.
bool slide_lands_on_b(const numeric::Quadric& q, const Vec3& pa, const Vec3& pb);

//! §4.3: the target t of a collapse of two unpinned endpoints before it is projected onto S: the optimum
//! of q when it exists and |o - m|² <= |pb - pa|² (m the midpoint), else the one of pa, pb, m (in this
//! order) with the smallest Q, the earlier on a tie.
Vec3 unprojected_target(const numeric::Quadric& q, const Vec3& pa, const Vec3& pb);

//! §4.3's regularity change of collapsing an edge whose endpoints have valences da, db and whose opposite
//! vertices have du1, du2: the valence deviations (valence_deviation.hpp) of the merged vertex
//! (da + db - 4) and the opposite vertices (one less each) after the collapse, minus those of the four
//! vertices before. No other vertex's valence changes. Inline: it runs for every edge an operation
//! touches.
inline int regularity_change(unsigned da, unsigned db, unsigned du1, unsigned du2) {
  const long a = da;
  const long b = db;
  const long u1 = du1;
  const long u2 = du2;
  const long after = valence_deviation(a + b - 4) + valence_deviation(u1 - 1) + valence_deviation(u2 - 1);
  const long before = valence_deviation(a) + valence_deviation(b) + valence_deviation(u1) + valence_deviation(u2);
  return static_cast<int>(after - before);
}

//! §4.3's regularity factor 2^(k * regularity_change), k = regularity_weight: a power of two, so it
//! scales the length term exactly.
inline double regularity_factor(unsigned da, unsigned db, unsigned du1, unsigned du2, unsigned regularity_weight) {
  return std::ldexp(1.0, static_cast<int>(regularity_weight) * regularity_change(da, db, du1, du2));
}

//! The cost's length term (w * factor) * |pb - pa|², computed exactly as collapse_cost computes it.
inline double length_term(const Vec3& pa, const Vec3& pb, double length_weight, double factor) {
  return (length_weight * factor) * squared_norm(pb - pa);
}

//! §4.3's cost Q(p) + (w * factor) * |pb - pa|², factor the regularity factor.
inline double collapse_cost(const numeric::Quadric& q, const Vec3& p, const Vec3& pa, const Vec3& pb,
                            double length_weight, double factor) {
  return numeric::evaluate(q, p) + length_term(pa, pb, length_weight, factor);
}

//! §4.5 rule 1 for a flip of (x, y) into (o1, o2): d(x) >= 6, d(y) >= 6, d(o1) <= 6, d(o2) <= 6.
inline bool flip_valences_allowed(unsigned dx, unsigned dy, unsigned do1, unsigned do2) {
  return dx >= 6 && dy >= 6 && do1 <= 6 && do2 <= 6;
}

//! §4.5 rule 4 given the unit normals of the eight faces of G (f1's n1 and f2's n2 among them): none is
//! the zero vector and each has dot products >= flatness with n1 and with n2.
bool flat_enough(std::span<const Vec3> normals, const Vec3& n1, const Vec3& n2, double flatness);

//! §4.3 rule 5's choice of placement: `projected` if safe(projected); else, unless an endpoint is pinned,
//! at_a if safe(at_a), else at_b if safe(at_b); nothing when none is (the collapse is not allowed).
//! Placement has a member `position` (a Vec3); safe(const Vec3&) is rule 5's test.
template <class Placement, class Safe>
std::optional<Placement> choose_placement(const Placement& projected, const Placement& at_a, const Placement& at_b,
                                          bool endpoint_pinned, const Safe& safe) {
  if (safe(projected.position)) return projected;
  if (endpoint_pinned) return std::nullopt;
  if (safe(at_a.position)) return at_a;
  if (safe(at_b.position)) return at_b;
  return std::nullopt;
}

//! The collapse loop of §4.4 and its stop (§4.6), starting with `faces` live faces: while faces exceed
//! the target, collapse() collapses the allowed edge of smallest key and returns true, or returns false
//! when no edge is allowed; then flip_pass() runs a flip pass (§4.5) and returns the number of flips,
//! and a pass that flips nothing stops. Reports progress as DecimateOptions::on_progress promises.
template <class Collapse, class FlipPass>
DecimateResult run_collapse_loop(std::size_t faces, const DecimateOptions& options, const Collapse& collapse,
                                 const FlipPass& flip_pass) {
  DecimateResult result;
  result.faces_before = faces;
  while (true) {
    if (faces <= options.target_faces) {
      result.stop_reason = kTargetReached;
      break;
    }
    if (collapse()) {
      faces -= 2;
      ++result.collapses;
      if (options.on_progress && result.collapses % kProgressInterval == 0) {
        options.on_progress(decimation_progress(result.faces_before, faces, options.target_faces));
      }
      continue;
    }
    ++result.flip_passes;
    const std::size_t flipped = flip_pass();
    if (flipped == 0) {
      result.stop_reason = kNoFlipPossible;
      break;
    }
    result.flips += flipped;
  }
  result.faces_after = faces;
  if (options.on_progress) options.on_progress(decimation_progress(result.faces_before, faces, options.target_faces));
  return result;
}

}  // namespace mesh567
