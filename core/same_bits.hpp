#pragma once
//! Bit-for-bit equality of two soups (and of two points): what "the same output" means between the two implementations,
//! across thread counts and through a write and a read. TriangleSoup's == compares coordinates as
//! doubles, so it takes 0.0 for -0.0 and never finds a NaN equal to itself.

#include <bit>
#include <cstddef>
#include <cstdint>

#include "core/triangle_soup.hpp"

namespace mesh567 {

//! Bit-for-bit equality of two points (Vec3's == takes 0.0 for -0.0): what a cache of values computed at a
//! position may rely on.
inline bool same_bits(const Vec3& a, const Vec3& b) {
  for (const auto member : {&Vec3::x, &Vec3::y, &Vec3::z}) {
    if (std::bit_cast<std::uint64_t>(a.*member) != std::bit_cast<std::uint64_t>(b.*member)) return false;
  }
  return true;
}

inline bool same_bits(const TriangleSoup& a, const TriangleSoup& b) {
  if (a.positions.size() != b.positions.size() || a.triangles != b.triangles || a.colors != b.colors) return false;
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    if (!same_bits(a.positions[i], b.positions[i])) return false;
  }
  return true;
}

}  // namespace mesh567
