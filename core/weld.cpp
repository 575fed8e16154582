#include "core/weld.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace mesh567 {

namespace {

//! Bits that are equal exactly when the coordinates are, giving a total order even with NaNs.
std::uint64_t key(double value) { return std::bit_cast<std::uint64_t>(value == 0.0 ? 0.0 : value); }

std::array<std::uint64_t, 3> key(const Vec3& p) { return {key(p.x), key(p.y), key(p.z)}; }

}  // namespace

WeldResult weld_coincident_vertices(TriangleSoup& soup) {
  const std::size_t n = soup.positions.size();
  if (!soup.colors.empty() && soup.colors.size() != n) {
    throw std::invalid_argument("weld_coincident_vertices: colors must be empty or one per vertex");
  }
  for (const Triangle& triangle : soup.triangles) {
    if (triangle[0] >= n || triangle[1] >= n || triangle[2] >= n) {
      throw std::invalid_argument("weld_coincident_vertices: a triangle index is out of range");
    }
  }
  std::vector<std::array<std::uint64_t, 3>> keys(n);
  for (std::size_t i = 0; i < n; ++i) {
    keys[i] = key(soup.positions[i]);
  }
  std::vector<VertexIndex> order(n);
  std::iota(order.begin(), order.end(), VertexIndex{0});
  // Ties broken by index, so the first vertex of each run is the first occurrence.
  std::sort(order.begin(), order.end(), [&](VertexIndex a, VertexIndex b) {
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });
  std::vector<VertexIndex> representative(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool starts_run = i == 0 || keys[order[i]] != keys[order[i - 1]];
    representative[order[i]] = starts_run ? order[i] : representative[order[i - 1]];
  }

  std::vector<VertexIndex> new_index(n);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (representative[i] == i) {
      new_index[i] = static_cast<VertexIndex>(kept);
      soup.positions[kept] = soup.positions[i];
      if (!soup.colors.empty()) {
        soup.colors[kept] = soup.colors[i];
      }
      ++kept;
    } else {
      new_index[i] = new_index[representative[i]];
    }
  }
  soup.positions.resize(kept);
  if (!soup.colors.empty()) {
    soup.colors.resize(kept);
  }

  std::size_t faces_kept = 0;
  for (const Triangle& triangle : soup.triangles) {
    const Triangle mapped = {new_index[triangle[0]], new_index[triangle[1]], new_index[triangle[2]]};
    if (mapped[0] != mapped[1] && mapped[1] != mapped[2] && mapped[2] != mapped[0]) {
      soup.triangles[faces_kept++] = mapped;
    }
  }
  const WeldResult result{n - kept, soup.triangles.size() - faces_kept};
  soup.triangles.resize(faces_kept);
  return result;
}

}  // namespace mesh567
