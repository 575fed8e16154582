#include "verify/support/surface_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>


namespace mesh567::verify {

double bounding_box_diagonal(const TriangleSoup& soup) {
  Vec3 lo = soup.positions.front();
  Vec3 hi = soup.positions.front();
  for (const Vec3& p : soup.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return norm(hi - lo);
}

namespace {

using Real = long double;

struct Vec2L {
  Real x;
  Real y;
};

struct Vec3L {
  Real x;
  Real y;
  Real z;
};

Vec3L minus(const Vec3& a, const Vec3& b) {
  return {static_cast<Real>(a.x) - b.x, static_cast<Real>(a.y) - b.y, static_cast<Real>(a.z) - b.z};
}
Real dot3(const Vec3L& a, const Vec3L& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3L scaled(const Vec3L& a, Real s) { return {a.x * s, a.y * s, a.z * s}; }
Vec3L less(const Vec3L& a, const Vec3L& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

Real segment_distance2(const Vec2L& p, const Vec2L& a, const Vec2L& b) {
  const Vec2L ab{b.x - a.x, b.y - a.y};
  const Real length2 = ab.x * ab.x + ab.y * ab.y;
  Real t = length2 > 0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / length2 : 0;
  t = std::clamp<Real>(t, 0, 1);
  const Real dx = p.x - (a.x + t * ab.x);
  const Real dy = p.y - (a.y + t * ab.y);
  return dx * dx + dy * dy;
}

//! Point-triangle distance in an orthonormal frame of the triangle's plane built from its longest edge,
//! in extended precision: the closest-point formula of the numeric kernel loses most of its digits on
//! the slivers some real meshes have (a point inside one can measure 1e-7 of the diagonal away), and a
//! test must not fail because of its own ruler.
Real distance_to_triangle(const Vec3& p, const Vec3& a0, const Vec3& b0, const Vec3& c0) {
  std::array<Vec3, 3> corner{a0, b0, c0};
  std::size_t longest = 0;
  Real longest2 = -1;
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3L e = minus(corner[(i + 1) % 3], corner[i]);
    if (dot3(e, e) > longest2) {
      longest2 = dot3(e, e);
      longest = i;
    }
  }
  const Vec3& a = corner[longest];
  const Vec3& b = corner[(longest + 1) % 3];
  const Vec3& c = corner[(longest + 2) % 3];
  const Vec3L ap = minus(p, a);
  if (!(longest2 > 0)) return std::sqrt(dot3(ap, ap));
  const Vec3L e1 = scaled(minus(b, a), 1 / std::sqrt(longest2));
  const Vec3L ac = minus(c, a);
  const Vec3L w = less(ac, scaled(e1, dot3(ac, e1)));
  const Real width = std::sqrt(dot3(w, w));
  const Vec2L pa{0, 0};
  const Vec2L pb{std::sqrt(longest2), 0};
  if (!(width > 0)) {
    // Collinear corners: the distance to the segment they span, across and along it.
    const Vec3L across = less(ap, scaled(e1, dot3(ap, e1)));
    const Real along = segment_distance2({dot3(ap, e1), 0}, pa, pb);
    return std::sqrt(dot3(across, across) + along);
  }
  const Vec3L e2 = scaled(w, 1 / width);
  const Vec3L normal_part = less(less(ap, scaled(e1, dot3(ap, e1))), scaled(e2, dot3(ap, e2)));
  const Vec2L q{dot3(ap, e1), dot3(ap, e2)};
  const Vec2L pc{dot3(ac, e1), width};
  const auto left_of = [](const Vec2L& u, const Vec2L& v, const Vec2L& x) {
    return (v.x - u.x) * (x.y - u.y) - (v.y - u.y) * (x.x - u.x) >= 0;
  };
  Real in_plane2 = 0;
  if (!(left_of(pa, pb, q) && left_of(pb, pc, q) && left_of(pc, pa, q))) {
    in_plane2 = std::min({segment_distance2(q, pa, pb), segment_distance2(q, pb, pc), segment_distance2(q, pc, pa)});
  }
  return std::sqrt(dot3(normal_part, normal_part) + in_plane2);
}

}  // namespace

double distance_to_surface(const Vec3& p, const TriangleSoup& surface) {
  Real best = std::numeric_limits<Real>::infinity();
  for (const Triangle& t : surface.triangles) {
    best = std::min(best, distance_to_triangle(p, surface.positions[t[0]], surface.positions[t[1]], surface.positions[t[2]]));
  }
  return static_cast<double>(best);
}

bool within_distance_of_surface(const Vec3& p, const TriangleSoup& surface, double tolerance) {
  // The distance to a triangle is at least the distance to its bounding box; the slack covers the
  // rounding of the box's bounds in doubles, so that no triangle within tolerance is skipped.
  const double magnitude = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  const double slack = 2.0 * tolerance + 4.0 * std::numeric_limits<double>::epsilon() * magnitude;
  const auto outside = [&](double v, double a, double b, double c) {
    return v < std::min({a, b, c}) - slack || v > std::max({a, b, c}) + slack;
  };
  for (const Triangle& t : surface.triangles) {
    const Vec3& a = surface.positions[t[0]];
    const Vec3& b = surface.positions[t[1]];
    const Vec3& c = surface.positions[t[2]];
    if (outside(p.x, a.x, b.x, c.x) || outside(p.y, a.y, b.y, c.y) || outside(p.z, a.z, b.z, c.z)) continue;
    if (static_cast<double>(distance_to_triangle(p, a, b, c)) <= tolerance) return true;
  }
  return false;
}

std::vector<std::size_t> positions_off_surface(const TriangleSoup& mesh, const TriangleSoup& surface,
                                               double relative_tolerance) {
  const double tolerance = relative_tolerance * bounding_box_diagonal(surface);
  std::vector<std::size_t> off;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!within_distance_of_surface(mesh.positions[i], surface, tolerance)) off.push_back(i);
  }
  return off;
}

}  // namespace mesh567::verify
