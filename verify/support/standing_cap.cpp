#include "verify/support/standing_cap.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "core/generate/closed_meshes.hpp"
#include "core/numeric/face_geometry.hpp"

namespace mesh567::verify {
namespace {

//! The unit vector along the part of v orthogonal to the unit vectors e and n (themselves orthogonal).
Vec3 orthogonal_part(Vec3 v, const Vec3& e, const Vec3& n) {
  v = v - dot(v, e) * e;
  v = v - dot(v, n) * n;
  return v / norm(v);
}

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace

// One face (o1, b, c) of the icosahedron, split, seen from outside, before and after o1 moves (after, o1
// sits 0.13 |x - y| from the middle of (x, y), lifted towards the viewer and leaning back over f2):
//
//            o1
//           /  \                    x ----o1---- y    the cap (x, y, o1): 150 degrees at o1
//          x----y          ->        \          /
//         / \ f2/ \                    \   f2   /     f2 = (y, x, o2), the centre face
//        b---o2---c                    \      /
//                                        o2           (squat: o2 moved towards x-y, 135 degrees)
StandingCap standing_cap(bool squat) {
  const TriangleSoup icosahedron = generate::icosahedron();
  StandingCap out;
  TriangleSoup& soup = out.mesh;
  soup.positions = icosahedron.positions;
  std::map<std::pair<VertexIndex, VertexIndex>, VertexIndex> midpoints;
  const auto midpoint = [&](VertexIndex a, VertexIndex b) {
    const std::pair<VertexIndex, VertexIndex> key = std::minmax(a, b);
    if (const auto it = midpoints.find(key); it != midpoints.end()) return it->second;
    const Vec3 m = (soup.positions[a] + soup.positions[b]) / 2.0;
    soup.positions.push_back(m / norm(m));
    return midpoints[key] = static_cast<VertexIndex>(soup.positions.size() - 1);
  };
  for (const Triangle& t : icosahedron.triangles) {
    const VertexIndex ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
    soup.triangles.push_back({t[0], ab, ca});
    soup.triangles.push_back({ab, t[1], bc});
    soup.triangles.push_back({ca, bc, t[2]});
    soup.triangles.push_back({ab, bc, ca});
  }
  const Triangle& first = icosahedron.triangles.front();
  out.o1 = first[0];
  out.x = midpoint(first[0], first[1]);
  out.y = midpoint(first[2], first[0]);
  out.o2 = midpoint(first[1], first[2]);

  std::vector<Vec3>& p = soup.positions;
  const Vec3 middle = (p[out.x] + p[out.y]) / 2.0;
  const double half = norm(p[out.y] - p[out.x]) / 2.0;
  const Vec3 along = (p[out.y] - p[out.x]) / norm(p[out.y] - p[out.x]);
  const Vec3 up = numeric::unit_normal(p[out.y], p[out.x], p[out.o2]);
  // An apex at distance half / tan(angle / 2) from the middle of (x, y), at right angles to it, sees
  // (x, y) under that angle.
  const Vec3 away = orthogonal_part(p[out.o1] - middle, along, up);
  const double cap_distance = half / std::tan(radians(150.0) / 2.0);
  const double tilt = radians(110.0);
  p[out.o1] = middle + cap_distance * (std::cos(tilt) * away + std::sin(tilt) * up);
  if (squat) {
    const Vec3 towards_o2 = orthogonal_part(p[out.o2] - middle, along, up);
    p[out.o2] = middle + (half / std::tan(radians(135.0) / 2.0)) * towards_o2;
  }
  return out;
}

}  // namespace mesh567::verify
