#include "core/phases/inversion_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

#include "core/canonical_triangle.hpp"
#include "core/metrics/inverted_face.hpp"
#include "core/numeric/closest_point.hpp"
#include "core/numeric/face_geometry.hpp"

namespace mesh567 {
namespace {

// The certificate compares distances computed with rounding (closest points, norms) whose absolute error
// is a few ulps of the coordinate scale (the hierarchy's pruning assumes the same, triangle_bvh.cpp):
// 2^-30 of the scale is far above it and far below any geometry.
constexpr double kMargin = 0x1p-30;

// The cone test bounds angles through cosines and sines computed with rounding: a sine found from a
// cosine near 1 may be off by about sqrt(2^-52) = 1.5e-8, everything else by a few ulps. With the bounds
// widened by kConeSlack and the cosine of the widest angle required to exceed kConeMargin, the exact dot
// product of the two area vectors exceeds 1e-7 times the product of their norms, far above the rounding
// of the computed dot product (3 * 2^-53 times that product). Squared norms outside [kTiny, kHuge] could
// lose that relative accuracy to underflow or overflow: such a face or neighbourhood is not tested.
constexpr double kConeSlack = 1e-7;
constexpr double kConeMargin = 1e-6;
constexpr double kTiny = 1e-250;
constexpr double kHuge = 1e250;

bool measurable(double squared_norm_value) { return squared_norm_value >= kTiny && squared_norm_value <= kHuge; }

}  // namespace

InversionCheck::InversionCheck(const InputSurface& surface)
    : surface_(surface), near_(surface.positions().size()) {
  double scale = 0.0;
  for (const Vec3& p : surface.positions()) scale = std::max({scale, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  margin_ = scale * kMargin;
}

void InversionCheck::ring_of(VertexIndex j, std::vector<VertexIndex>& ring) const {
  ring.assign(surface_.stars().neighbours(j).begin(), surface_.stars().neighbours(j).end());
  ring.insert(std::lower_bound(ring.begin(), ring.end(), j), j);
}

void InversionCheck::build(VertexIndex j, Neighbourhood& n, std::vector<VertexIndex>& ring) const {
  ring_of(j, ring);
  n.clearance = std::sqrt(surface_.triangles().squared_distance_avoiding(surface_.positions()[j], ring));
  set_cone(n, ring);
}

void InversionCheck::build_once(VertexIndex j, Neighbourhood& n) const {
  std::uint8_t seen = kUnbuilt;
  if (n.state.compare_exchange_strong(seen, kBuilding, std::memory_order_acquire)) {
    thread_local std::vector<VertexIndex> ring;
    build(j, n, ring);
    n.state.store(kBuilt, std::memory_order_release);
    n.state.notify_all();
    return;
  }
  while (seen != kBuilt) {
    n.state.wait(seen, std::memory_order_acquire);
    seen = n.state.load(std::memory_order_acquire);
  }
}

// The stars of the ring list a triangle with two or three corners in it more than once: a triangle seen
// twice changes neither the cone's bounds nor the nearest triangle, so none is removed.
template <typename Visit>
void InversionCheck::for_each_area(std::span<const VertexIndex> ring, const Visit& visit) const {
  const std::vector<Vec3>& p = surface_.positions();
  for (const VertexIndex w : ring) {
    for (const Triangle& t : surface_.stars().triangles(w)) {
      if (!visit(numeric::area_vector(p[t[0]], p[t[1]], p[t[2]]))) return;
    }
  }
}

void InversionCheck::set_cone(Neighbourhood& n, std::span<const VertexIndex> ring) const {
  // A zero area vector has a zero dot product with every face, which is not negative: it needs no cone.
  Vec3 sum;
  bool measured = true;
  for_each_area(ring, [&](const Vec3& a) {
    if (a == Vec3{}) return true;
    const double a2 = squared_norm(a);
    measured = measurable(a2);
    sum = sum + a / std::sqrt(a2);
    return measured;
  });
  const double s2 = squared_norm(sum);
  if (!measured || !measurable(s2)) return;
  n.axis = sum / std::sqrt(s2);
  double cosine = 1.0;
  for_each_area(ring, [&](const Vec3& a) {
    if (a != Vec3{}) cosine = std::min(cosine, dot(n.axis, a) / norm(a));
    return true;
  });
  cosine -= kConeSlack;
  if (!(cosine > 0.0)) return;
  n.cone_cosine = cosine;
  n.cone_sine = std::min(1.0, std::sqrt(1.0 - cosine * cosine) + kConeSlack);
}

bool InversionCheck::within_cone(const Neighbourhood& n, const Vec3& area) {
  const double a2 = squared_norm(area);
  if (!(n.cone_cosine > 0.0) || !measurable(a2)) return false;
  // cos(phi + theta) >= cos(phi) cos(theta) - sin(phi) sin(theta) with phi the face's angle to the axis and
  // theta any neighbourhood vector's, both below 90 degrees.
  const double cosine = dot(area, n.axis) / std::sqrt(a2) - kConeSlack;
  if (!(cosine > 0.0)) return false;
  const double sine = std::sqrt(std::max(0.0, 1.0 - cosine * cosine)) + kConeSlack;
  return cosine * n.cone_cosine - sine * n.cone_sine > kConeMargin;
}

std::optional<bool> InversionCheck::inverted_by_nearest_in(VertexIndex j, const Vec3& g, const Vec3& area) {
  thread_local std::vector<VertexIndex> ring;
  ring_of(j, ring);
  const std::vector<Vec3>& p = surface_.positions();
  double best = std::numeric_limits<double>::infinity();
  Triangle best_triangle{};
  Triangle best_sorted{};
  bool tied = false;
  // The answer depends only on the set of distinct triangles (the nearest by (d2, sorted corners), tied
  // when two different ones share the best rank), and the stars list each triangle with its canonical
  // corners: a triangle with a corner u < w in the ring was seen in u's star and is skipped in w's.
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const VertexIndex w = ring[i];
    const auto seen = [&](VertexIndex u) {
      return u < w && std::binary_search(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(i), u);
    };
    for (const Triangle& t : surface_.stars().triangles(w)) {
      if (seen(t[0]) || seen(t[1]) || seen(t[2])) continue;
      // TriangleBvh::nearest's ranking, computed as it computes it.
      const double d2 = squared_norm(g - numeric::closest_point_on_triangle(g, p[t[0]], p[t[1]], p[t[2]]));
      const Triangle s = sorted(t);
      if (d2 < best || (d2 == best && s < best_sorted)) {
        best = d2;
        best_triangle = t;
        best_sorted = s;
        tied = false;
      } else if (d2 == best && s == best_sorted && t != best_triangle) {
        tied = true;
      }
    }
  }
  if (tied) return std::nullopt;
  return dot(area, numeric::area_vector(p[best_triangle[0]], p[best_triangle[1]], p[best_triangle[2]])) < 0.0;
}

bool InversionCheck::inverted(const Vec3& p0, const Vec3& p1, const Vec3& p2, const std::array<VertexIndex, 3>& hints) {
  const Vec3 centroid = (p0 + p1 + p2) / 3.0;
  const Vec3 area = numeric::area_vector(p0, p1, p2);
  // Every triangle outside j's neighbourhood is at least clearance - e from the centroid, e its distance
  // to P_S(j), and j's star at most e away (P_S(j) is on it), or at most its exact distance d: the cheap
  // test 2e < clearance first for every hint, then e + d < clearance for the nearest hint only.
  const Neighbourhood* decisive = nullptr;
  VertexIndex decisive_hint = 0;
  const Neighbourhood* nearest = nullptr;
  VertexIndex nearest_hint = 0;
  double nearest_e = 0.0;
  for (const VertexIndex j : hints) {
    if (surface_.stars().triangles(j).empty()) continue;
    const Neighbourhood& n = neighbourhood(j);
    const double e = norm(centroid - surface_.positions()[j]);
    if (2.0 * e + margin_ < n.clearance) {
      decisive = &n;
      decisive_hint = j;
      break;
    }
    if (e + margin_ < n.clearance && (nearest == nullptr || e < nearest_e)) {
      nearest = &n;
      nearest_hint = j;
      nearest_e = e;
    }
  }
  if (decisive == nullptr && nearest != nullptr &&
      nearest_e + std::sqrt(surface_.stars().project(centroid, nearest_hint).distance2) + margin_ < nearest->clearance) {
    decisive = nearest;
    decisive_hint = nearest_hint;
  }
  if (decisive != nullptr) {
    if (within_cone(*decisive, area)) return false;
    if (const std::optional<bool> answer = inverted_by_nearest_in(decisive_hint, centroid, area)) return *answer;
  }
  return metrics::is_inverted(surface_.triangles(), p0, p1, p2);
}

}  // namespace mesh567
