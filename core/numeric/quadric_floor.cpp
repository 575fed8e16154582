#include "core/numeric/quadric_floor.hpp"

#include <algorithm>
#include <cmath>

namespace mesh567::numeric {
namespace {

constexpr double kUnitRoundoff = 0x1p-53;

}  // namespace

double max_abs_entry(const Quadric& q) {
  return std::max({std::fabs(q.xx), std::fabs(q.xy), std::fabs(q.xz), std::fabs(q.xw), std::fabs(q.yy),
                   std::fabs(q.yz), std::fabs(q.yw), std::fabs(q.zz), std::fabs(q.zw), std::fabs(q.ww)});
}

// A face quadric's entries are single rounded products of the double normal and offset: error at most
// u·|entry|. Summing k of them adds at most u·|partial sum| per addition, and each partial sum is at
// most Σ|entries|·(1 + ku), so E <= (k + 1)u·Σ and M <= Σ(1 + ku); with k <= 8 faces around a vertex of
// valence <= 8, E + 34u·M <= 45u·Σ < 64u·Σ.
double summed_slack(double face_entries) { return 64.0 * kUnitRoundoff * face_entries; }

// E_merged <= E_a + E_b + u·M_merged(1 + u) (the rounding of one addition per entry), and E <= T, so
// E_merged + 34u·M_merged <= T_a + T_b + 35.1u·M_merged; the factors 1 + 4u and 36 cover this
// computation's own rounding.
double merged_slack(double slack_a, double slack_b, const Quadric& merged) {
  return (slack_a + slack_b) * (1.0 + 4.0 * kUnitRoundoff) + 36.0 * kUnitRoundoff * max_abs_entry(merged);
}

}  // namespace mesh567::numeric
