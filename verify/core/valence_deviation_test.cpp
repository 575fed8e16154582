// Enhancement's regularity test for a flip (ALGORITHM.md 5.5.1 rule 6): exhaustively over valences 3..9,
// a flip it allows never takes a 5-6-7 vertex out of 5..7, and on 5-6-7 vertices it allows exactly the
// flips that lower the number of irregular vertices among the four.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>

#include "core/phases/valence_deviation.hpp"

namespace mesh567 {
namespace {

bool in_567(std::size_t d) { return d >= 5 && d <= 7; }

TEST(ValenceDeviation, ExamplesFromTheText) {
  EXPECT_TRUE(flip_lowers_valence_deviation(7, 7, 5, 5));   // D 4 -> 0
  EXPECT_TRUE(flip_lowers_valence_deviation(7, 6, 5, 5));   // D 3 -> 1
  EXPECT_FALSE(flip_lowers_valence_deviation(6, 6, 5, 5));  // D 2 -> 2
  EXPECT_FALSE(flip_lowers_valence_deviation(6, 6, 6, 6));  // D 0 -> 4
  // x at 5 would fall to 4: its term grows by 3, which the other three's -1 each only cancel.
  EXPECT_FALSE(flip_lowers_valence_deviation(5, 7, 5, 5));
  EXPECT_FALSE(flip_lowers_valence_deviation(7, 7, 5, 7));
}

TEST(ValenceDeviation, LoweringItKeepsEveryValenceIn567) {
  std::size_t allowed = 0;
  for (std::size_t x = 3; x <= 9; ++x) {
    for (std::size_t y = 3; y <= 9; ++y) {
      for (std::size_t o1 = 3; o1 <= 9; ++o1) {
        for (std::size_t o2 = 3; o2 <= 9; ++o2) {
          const std::array<std::size_t, 4> before{x, y, o1, o2};
          const std::array<std::size_t, 4> after{x - 1, y - 1, o1 + 1, o2 + 1};
          const bool lowers = flip_lowers_valence_deviation(x, y, o1, o2);
          if (!std::all_of(before.begin(), before.end(), in_567)) continue;
          const auto irregular = [](const std::array<std::size_t, 4>& d) {
            return std::count_if(d.begin(), d.end(), [](std::size_t k) { return k != 6; });
          };
          if (lowers) {
            ++allowed;
            EXPECT_TRUE(std::all_of(after.begin(), after.end(), in_567)) << x << y << o1 << o2;
          }
          if (std::all_of(after.begin(), after.end(), in_567)) {
            EXPECT_EQ(lowers, irregular(after) < irregular(before)) << x << y << o1 << o2;
          }
        }
      }
    }
  }
  // 7,7,5,5 and the four ways to have one of the four at 6 instead.
  EXPECT_EQ(allowed, 5U);
}

}  // namespace
}  // namespace mesh567
