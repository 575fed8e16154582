#include "core/metrics/triangle_bvh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/metrics/canonical_corners.hpp"
#include "core/metrics/soup_preconditions.hpp"
#include "core/numeric/closest_point.hpp"

namespace mesh567::metrics {

struct TriangleBvh::BuildItem {
  Vec3 centroid;
  std::uint32_t triangle;
};

namespace {

constexpr std::uint32_t kLeafSize = 8;

// A tree of median splits over at most 2^32 triangles is at most 33 levels deep, and the traversal keeps
// at most one pending sibling per level.
constexpr std::size_t kStackSize = 64;

// Box distances are rounded, and so are the kernel's closest points; pruning a box whose computed distance
// merely rounds above a triangle's computed distance would make the answer differ from a brute-force scan.
// Boxes are therefore grown by far more than the kernel's absolute error (a few ulps of the coordinate
// scale) and their squared distances shrunk by far more than the relative rounding of a sum of squares.
constexpr double kBoxGrowth = 0x1p-40;
constexpr double kBoxShrink = 1.0 - 0x1p-40;

double coordinate(const Vec3& v, int axis) { return axis == 0 ? v.x : (axis == 1 ? v.y : v.z); }

float float_below(double value) {
  const auto f = static_cast<float>(value);
  return static_cast<double>(f) > value ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}

float float_above(double value) {
  const auto f = static_cast<float>(value);
  return static_cast<double>(f) < value ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

double squared_gap(double value, float lo_bound, float hi_bound) {
  const auto lo = static_cast<double>(lo_bound);
  const auto hi = static_cast<double>(hi_bound);
  if (value < lo) return (lo - value) * (lo - value);
  if (value > hi) return (value - hi) * (value - hi);
  return 0.0;
}

}  // namespace

TriangleBvh::TriangleBvh(const TriangleSoup& soup) {
  require_measurable(soup, "TriangleBvh");
  const auto count = static_cast<std::uint32_t>(soup.triangles.size());

  std::vector<BuildItem> items(count);
  for (std::uint32_t f = 0; f < count; ++f) {
    const std::array<Vec3, 3> c = canonical_corners(soup, soup.triangles[f]);
    items[f] = {(c[0] + c[1] + c[2]) / 3.0, f};
  }
  // Median splits leave at least kLeafSize / 2 triangles per leaf.
  nodes_.reserve(4 * static_cast<std::size_t>(count / kLeafSize + 1));
  build(items, 0, count);

  slot_corners_.resize(count);
  slot_triangle_.resize(count);
  slot_sorted_.resize(count);
  slot_of_triangle_.resize(count);
  double scale = 0.0;
  for (std::uint32_t slot = 0; slot < count; ++slot) {
    const std::uint32_t f = items[slot].triangle;
    slot_triangle_[slot] = f;
    slot_of_triangle_[f] = slot;
    slot_corners_[slot] = canonical_corners(soup, soup.triangles[f]);
    slot_sorted_[slot] = sorted(soup.triangles[f]);
    for (const Vec3& p : slot_corners_[slot]) {
      scale = std::max({scale, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    }
  }

  // Children come after their parent in the depth-first order, so a backward sweep sees them first.
  const double growth = scale * kBoxGrowth;
  for (std::size_t n = nodes_.size(); n-- > 0;) {
    Node& node = nodes_[n];
    if (node.count > 0) {
      std::array<double, 3> lo;
      std::array<double, 3> hi;
      lo.fill(std::numeric_limits<double>::infinity());
      hi.fill(-std::numeric_limits<double>::infinity());
      for (std::uint32_t slot = node.first; slot < node.first + node.count; ++slot) {
        for (const Vec3& p : slot_corners_[slot]) {
          for (int axis = 0; axis < 3; ++axis) {
            const auto a = static_cast<std::size_t>(axis);
            lo[a] = std::min(lo[a], coordinate(p, axis) - growth);
            hi[a] = std::max(hi[a], coordinate(p, axis) + growth);
          }
        }
      }
      for (std::size_t a = 0; a < 3; ++a) {
        node.lo[a] = float_below(lo[a]);
        node.hi[a] = float_above(hi[a]);
      }
    } else {
      const Node& left = nodes_[n + 1];
      const Node& right = nodes_[node.first];
      for (std::size_t a = 0; a < 3; ++a) {
        node.lo[a] = std::min(left.lo[a], right.lo[a]);
        node.hi[a] = std::max(left.hi[a], right.hi[a]);
      }
    }
  }
}

void TriangleBvh::build(std::vector<BuildItem>& items, std::uint32_t begin, std::uint32_t end) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({{}, {}, begin, end - begin});
  if (end - begin <= kLeafSize) return;

  Vec3 lo = items[begin].centroid;
  Vec3 hi = lo;
  for (std::uint32_t i = begin + 1; i < end; ++i) {
    const Vec3& c = items[i].centroid;
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
  }
  const Vec3 extent = hi - lo;
  int axis = 0;
  if (extent.y > extent.x) axis = 1;
  if (extent.z > coordinate(extent, axis)) axis = 2;

  // A strict total order makes the two halves independent of how nth_element permutes its input.
  const std::uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(items.begin() + begin, items.begin() + middle, items.begin() + end,
                   [axis](const BuildItem& a, const BuildItem& b) {
                     const double ca = coordinate(a.centroid, axis);
                     const double cb = coordinate(b.centroid, axis);
                     return ca < cb || (ca == cb && a.triangle < b.triangle);
                   });
  build(items, begin, middle);
  const auto right = static_cast<std::uint32_t>(nodes_.size());
  build(items, middle, end);
  nodes_[index].first = right;
  nodes_[index].count = 0;
}

NearestTriangle TriangleBvh::nearest(const Vec3& p) const {
  const auto box_distance2 = [&p](const Node& node) {
    const double sum = squared_gap(p.x, node.lo[0], node.hi[0]) + squared_gap(p.y, node.lo[1], node.hi[1]) +
                       squared_gap(p.z, node.lo[2], node.hi[2]);
    return sum * kBoxShrink;
  };

  NearestTriangle best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  best.triangle = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t best_slot = 0;

  struct Pending {
    std::uint32_t node;
    double distance2;
  };
  std::array<Pending, kStackSize> stack;
  std::size_t size = 0;
  stack[size++] = {0, box_distance2(nodes_[0])};
  while (size > 0) {
    const Pending pending = stack[--size];
    if (pending.distance2 > best.squared_distance) continue;
    const Node& node = nodes_[pending.node];
    if (node.count > 0) {
      for (std::uint32_t slot = node.first; slot < node.first + node.count; ++slot) {
        const std::array<Vec3, 3>& c = slot_corners_[slot];
        const Vec3 q = numeric::closest_point_on_triangle(p, c[0], c[1], c[2]);
        const double d2 = squared_norm(p - q);
        const std::uint32_t triangle = slot_triangle_[slot];
        if (d2 < best.squared_distance ||
            (d2 == best.squared_distance &&
             (slot_sorted_[slot] < slot_sorted_[best_slot] ||
              (slot_sorted_[slot] == slot_sorted_[best_slot] && triangle < best.triangle)))) {
          best.squared_distance = d2;
          best.point = q;
          best.triangle = triangle;
          best_slot = slot;
        }
      }
      continue;
    }
    Pending closer{pending.node + 1, box_distance2(nodes_[pending.node + 1])};
    Pending farther{node.first, box_distance2(nodes_[node.first])};
    if (farther.distance2 < closer.distance2) std::swap(closer, farther);
    // The nearer child goes on top, so it is searched first and tightens the bound for the farther one.
    if (farther.distance2 <= best.squared_distance) stack[size++] = farther;
    if (closer.distance2 <= best.squared_distance) stack[size++] = closer;
  }
  best.distance = std::sqrt(best.squared_distance);
  return best;
}

double TriangleBvh::squared_distance_avoiding(const Vec3& p, std::span<const VertexIndex> vertices) const {
  const auto box_distance2 = [&p](const Node& node) {
    const double sum = squared_gap(p.x, node.lo[0], node.hi[0]) + squared_gap(p.y, node.lo[1], node.hi[1]) +
                       squared_gap(p.z, node.lo[2], node.hi[2]);
    return sum * kBoxShrink;
  };
  // `vertices` is a star's ring, a handful of indices: a scan beats a binary search.
  const auto avoided = [&](const Triangle& t) {
    return std::any_of(t.begin(), t.end(),
                       [&](VertexIndex w) { return std::find(vertices.begin(), vertices.end(), w) != vertices.end(); });
  };
  double best = std::numeric_limits<double>::infinity();
  // As in nearest(): each box's distance is computed once, when its parent is opened, and the nearer child
  // is searched first.
  struct Pending {
    std::uint32_t node;
    double distance2;
  };
  std::array<Pending, kStackSize> stack;
  std::size_t size = 0;
  stack[size++] = {0, box_distance2(nodes_[0])};
  while (size > 0) {
    const Pending pending = stack[--size];
    if (pending.distance2 > best) continue;
    const Node& node = nodes_[pending.node];
    if (node.count > 0) {
      for (std::uint32_t slot = node.first; slot < node.first + node.count; ++slot) {
        if (avoided(slot_sorted_[slot])) continue;
        const std::array<Vec3, 3>& c = slot_corners_[slot];
        best = std::min(best, squared_norm(p - numeric::closest_point_on_triangle(p, c[0], c[1], c[2])));
      }
      continue;
    }
    Pending closer{pending.node + 1, box_distance2(nodes_[pending.node + 1])};
    Pending farther{node.first, box_distance2(nodes_[node.first])};
    if (farther.distance2 < closer.distance2) std::swap(closer, farther);
    if (farther.distance2 <= best) stack[size++] = farther;
    if (closer.distance2 <= best) stack[size++] = closer;
  }
  return best;
}

std::array<Vec3, 3> TriangleBvh::corners(std::uint32_t triangle) const {
  return slot_corners_[slot_of_triangle_[triangle]];
}

}  // namespace mesh567::metrics
