#include "core/generate/self_intersections.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace mesh567::generate {

namespace {

// Whether segment p–q meets the closed triangle abc at a point strictly inside the segment. Möller–Trumbore
// with a relative tolerance: a segment nearly parallel to the plane is taken as missing it.
bool segment_crosses_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 d = q - p;
  const Vec3 e1 = b - a;
  const Vec3 e2 = c - a;
  const Vec3 h = cross(d, e2);
  const double det = dot(e1, h);
  const double scale = norm(d) * norm(e1) * norm(e2);
  if (std::abs(det) <= 1e-12 * scale) return false;
  const Vec3 s = p - a;
  const double u = dot(s, h) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 k = cross(s, e1);
  const double v = dot(d, k) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  const double t = dot(e2, k) / det;
  constexpr double kEnds = 1e-9;  // touching at a segment end is not crossing
  return t > kEnds && t < 1.0 - kEnds;
}

struct Box {
  Vec3 low;
  Vec3 high;
};

bool overlap(const Box& a, const Box& b) {
  return a.low.x <= b.high.x && b.low.x <= a.high.x && a.low.y <= b.high.y && b.low.y <= a.high.y &&
         a.low.z <= b.high.z && b.low.z <= a.high.z;
}

}  // namespace

bool triangles_cross(const std::array<Vec3, 3>& p, const Triangle& s, const std::array<Vec3, 3>& q, const Triangle& t) {
  std::size_t shared = 0;
  VertexIndex common = 0;
  for (const VertexIndex v : s) {
    if (std::find(t.begin(), t.end(), v) != t.end()) {
      ++shared;
      common = v;
    }
  }
  if (shared > 1) return false;
  const auto edges_cross = [&](const std::array<Vec3, 3>& from_p, const Triangle& from, const std::array<Vec3, 3>& onto) {
    for (std::size_t c = 0; c < 3; ++c) {
      const std::size_t d = (c + 1) % 3;
      if (shared == 1 && (from[c] == common || from[d] == common)) continue;
      if (segment_crosses_triangle(from_p[c], from_p[d], onto[0], onto[1], onto[2])) return true;
    }
    return false;
  };
  return edges_cross(p, s, q) || edges_cross(q, t, p);
}

std::optional<std::pair<std::size_t, std::size_t>> first_self_intersection(const TriangleSoup& soup) {
  const std::size_t n = soup.triangles.size();
  std::vector<Box> boxes(n);
  for (std::size_t f = 0; f < n; ++f) {
    const Triangle& t = soup.triangles[f];
    Box& box = boxes[f];
    box.low = box.high = soup.positions[t[0]];
    for (const VertexIndex v : t) {
      const Vec3& q = soup.positions[v];
      box.low = {std::min(box.low.x, q.x), std::min(box.low.y, q.y), std::min(box.low.z, q.z)};
      box.high = {std::max(box.high.x, q.x), std::max(box.high.y, q.y), std::max(box.high.z, q.z)};
    }
  }
  // Sweep along x: only faces whose x-intervals overlap are compared.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return boxes[a].low.x < boxes[b].low.x; });
  const auto corners = [&](std::size_t f) {
    const Triangle& t = soup.triangles[f];
    return std::array<Vec3, 3>{soup.positions[t[0]], soup.positions[t[1]], soup.positions[t[2]]};
  };
  std::optional<std::pair<std::size_t, std::size_t>> first;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t f = order[i];
    for (std::size_t j = i + 1; j < n && boxes[order[j]].low.x <= boxes[f].high.x; ++j) {
      const std::size_t g = order[j];
      if (!overlap(boxes[f], boxes[g]) || !triangles_cross(corners(f), soup.triangles[f], corners(g), soup.triangles[g])) {
        continue;
      }
      const std::pair<std::size_t, std::size_t> pair = std::minmax(f, g);
      if (!first || pair < *first) first = pair;
    }
  }
  return first;
}

}  // namespace mesh567::generate
