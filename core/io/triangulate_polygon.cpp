#include "core/io/triangulate_polygon.hpp"

#include <cmath>
#include <cstddef>

namespace mesh567 {

namespace {

struct Point2 {
  double u = 0.0;
  double v = 0.0;
};

//! Twice the signed area of (a, b, c): positive when counter-clockwise.
double orient(const Point2& a, const Point2& b, const Point2& c) {
  return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

bool same_point(const Point2& a, const Point2& b) { return a.u == b.u && a.v == b.v; }

//! Inclusive: a corner on an edge of a candidate ear blocks it, or the ear would leave a T-junction.
bool in_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  return orient(a, b, p) >= 0.0 && orient(b, c, p) >= 0.0 && orient(c, a, p) >= 0.0;
}

Vec3 newell_normal(std::span<const Vec3> positions, std::span<const VertexIndex> corners) {
  Vec3 normal;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec3& a = positions[corners[i]];
    const Vec3& b = positions[corners[(i + 1) % corners.size()]];
    normal.x += (a.y - b.y) * (a.z + b.z);
    normal.y += (a.z - b.z) * (a.x + b.x);
    normal.z += (a.x - b.x) * (a.y + b.y);
  }
  return normal;
}

//! Drops the coordinate the normal is most aligned with; swapping the remaining two when that component is
//! negative makes the polygon counter-clockwise in 2D whenever it is counter-clockwise about its normal.
std::vector<Point2> project(std::span<const Vec3> positions, std::span<const VertexIndex> corners,
                            const Vec3& normal) {
  const double ax = std::abs(normal.x);
  const double ay = std::abs(normal.y);
  const double az = std::abs(normal.z);
  std::vector<Point2> points;
  points.reserve(corners.size());
  for (const VertexIndex corner : corners) {
    const Vec3& p = positions[corner];
    if (az >= ax && az >= ay) {
      points.push_back(normal.z > 0.0 ? Point2{p.x, p.y} : Point2{p.y, p.x});
    } else if (ax >= ay) {
      points.push_back(normal.x > 0.0 ? Point2{p.y, p.z} : Point2{p.z, p.y});
    } else {
      points.push_back(normal.y > 0.0 ? Point2{p.z, p.x} : Point2{p.x, p.z});
    }
  }
  return points;
}

}  // namespace

bool triangulate_polygon(std::span<const Vec3> positions, std::span<const VertexIndex> corners,
                         std::vector<Triangle>& out) {
  const std::size_t n = corners.size();
  if (n < 3) {
    return false;
  }
  const Vec3 normal = newell_normal(positions, corners);
  if (!(squared_norm(normal) > 0.0)) {
    return false;
  }
  const std::vector<Point2> points = project(positions, corners, normal);

  std::vector<std::size_t> prev(n);
  std::vector<std::size_t> next(n);
  for (std::size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  std::vector<char> convex(n);
  const auto update_convex = [&](std::size_t i) {
    convex[i] = orient(points[prev[i]], points[i], points[next[i]]) > 0.0 ? 1 : 0;
  };
  for (std::size_t i = 0; i < n; ++i) {
    update_convex(i);
  }

  // Only a corner that is not strictly convex can lie inside an ear, so only those are tested.
  const auto is_ear = [&](std::size_t i) {
    if (convex[i] == 0) {
      return false;
    }
    const Point2& a = points[prev[i]];
    const Point2& b = points[i];
    const Point2& c = points[next[i]];
    for (std::size_t j = next[next[i]]; j != prev[i]; j = next[j]) {
      if (convex[j] == 0 && !same_point(points[j], a) && !same_point(points[j], b) &&
          !same_point(points[j], c) && in_triangle(points[j], a, b, c)) {
        return false;
      }
    }
    return true;
  };

  const std::size_t first_new = out.size();
  std::size_t remaining = n;
  std::size_t current = 0;
  std::size_t misses = 0;
  while (remaining > 3) {
    if (!is_ear(current)) {
      current = next[current];
      if (++misses > remaining) {
        out.resize(first_new);
        return false;
      }
      continue;
    }
    out.push_back({corners[prev[current]], corners[current], corners[next[current]]});
    const std::size_t before = prev[current];
    const std::size_t after = next[current];
    next[before] = after;
    prev[after] = before;
    --remaining;
    update_convex(before);
    update_convex(after);
    current = after;
    misses = 0;
  }
  if (convex[current] == 0) {
    out.resize(first_new);
    return false;
  }
  out.push_back({corners[prev[current]], corners[current], corners[next[current]]});
  return true;
}

}  // namespace mesh567
