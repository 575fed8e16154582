#pragma once
// What the optimized tests share: running both implementations on the same soup and describing the
// first difference between two soups (bit-for-bit on positions, so -0.0 and 0.0 differ).

#include <cstring>
#include <sstream>
#include <string>

#include "core/triangle_soup.hpp"

namespace mesh567::verify {

//! Empty when `optimized` and `reference` are identical soups: same vertex count, positions equal bit
//! for bit in the same order, same faces in the same order (both sides list faces sorted).
inline std::string first_difference(const TriangleSoup& optimized, const TriangleSoup& reference) {
  std::ostringstream out;
  if (optimized.positions.size() != reference.positions.size()) {
    out << "vertex count " << optimized.positions.size() << " (optimized) vs " << reference.positions.size();
    return out.str();
  }
  for (std::size_t i = 0; i < optimized.positions.size(); ++i) {
    if (std::memcmp(&optimized.positions[i], &reference.positions[i], sizeof(Vec3)) != 0) {
      const Vec3 &a = optimized.positions[i], &b = reference.positions[i];
      out.precision(17);
      out << "vertex " << i << ": (" << a.x << ", " << a.y << ", " << a.z << ") (optimized) vs (" << b.x << ", "
          << b.y << ", " << b.z << ")";
      return out.str();
    }
  }
  if (optimized.triangles.size() != reference.triangles.size()) {
    out << "face count " << optimized.triangles.size() << " (optimized) vs " << reference.triangles.size();
    return out.str();
  }
  for (std::size_t f = 0; f < optimized.triangles.size(); ++f) {
    const Triangle &a = optimized.triangles[f], &b = reference.triangles[f];
    if (a != b) {
      out << "face " << f << ": (" << a[0] << ", " << a[1] << ", " << a[2] << ") (optimized) vs (" << b[0] << ", "
          << b[1] << ", " << b[2] << ")";
      return out.str();
    }
  }
  return {};
}

}  // namespace mesh567::verify
