#include "core/io/triangulate_polygon.hpp"

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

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

//! A set of indices below a fixed bound with "smallest member not below i": a 64-ary tree of bit words,
//! O(log_64 n) per operation and n/8 bytes.
template <class Index>
class IndexSet {
 public:
  static constexpr Index kNone = ~Index{0};

  explicit IndexSet(Index size) {
    std::size_t words = size;
    do {
      words = (words + 63) / 64;
      levels_.emplace_back(words, 0);
    } while (words > 1);
  }

  void insert(Index i) {
    for (std::vector<std::uint64_t>& level : levels_) {
      level[i / 64] |= std::uint64_t{1} << (i % 64);
      i /= 64;
    }
  }

  void erase(Index i) {
    for (std::vector<std::uint64_t>& level : levels_) {
      level[i / 64] &= ~(std::uint64_t{1} << (i % 64));
      if (level[i / 64] != 0) {
        return;
      }
      i /= 64;
    }
  }

  //! The smallest member >= i, or kNone.
  Index next(Index i) const {
    for (std::size_t h = 0; h < levels_.size(); ++h) {
      if (i / 64 >= levels_[h].size()) {
        return kNone;
      }
      const std::uint64_t above = levels_[h][i / 64] >> (i % 64);
      if (above == 0) {
        i = i / 64 + 1;
        continue;
      }
      i = static_cast<Index>(i + static_cast<Index>(std::countr_zero(above)));
      for (std::size_t g = h; g-- > 0;) {
        i = static_cast<Index>(i * 64 + static_cast<Index>(std::countr_zero(levels_[g][i])));
      }
      return i;
    }
    return kNone;
  }

 private:
  std::vector<std::vector<std::uint64_t>> levels_;
};

//! Ear clipping with `Index` wide enough for n: 32 bits where they suffice, which halves the bookkeeping.
template <class Index>
bool clip_ears(const std::vector<Point2>& points, std::span<const VertexIndex> corners,
               std::vector<Triangle>& out) {
  constexpr Index kNone = ~Index{0};
  const auto n = static_cast<Index>(corners.size());
  std::vector<Index> prev(n);
  std::vector<Index> next(n);
  for (Index i = 0; i < n; ++i) {
    prev[i] = i == 0 ? n - 1 : i - 1;
    next[i] = i + 1 == n ? 0 : i + 1;
  }
  // Clipping only removes corners, so the ring keeps the input's order and the next corner along it is
  // the next larger index, wrapping. `candidates` holds every ring corner not known to be no ear: a corner
  // leaves it when its test fails and comes back when that result may have changed. Taking the first
  // candidate from the current corner on clips the ears in the order of walking the ring and testing every
  // corner, without the cost of the tests whose failure is already known.
  IndexSet<Index> candidates(n);
  for (Index i = 0; i < n; ++i) {
    candidates.insert(i);
  }
  // A corner leaves the ring convex and keeps that flag, so every corner flagged reflex is in the ring.
  std::vector<char> convex(n, 1);
  std::vector<Index> reflex;
  std::vector<Index> reflex_slot(n, kNone);
  // A failed test stays valid until the corner's neighbours change or the reflex corner found in its
  // triangle (its blocker) turns convex; each blocker keeps a doubly linked list of the corners it blocks.
  std::vector<Index> blocker(n, kNone);
  std::vector<Index> first_blocked(n, kNone);
  std::vector<Index> blocked_next(n, kNone);
  std::vector<Index> blocked_prev(n, kNone);

  const auto unblock = [&](Index i) {
    const Index j = blocker[i];
    if (j == kNone) {
      return;
    }
    (blocked_prev[i] == kNone ? first_blocked[j] : blocked_next[blocked_prev[i]]) = blocked_next[i];
    if (blocked_next[i] != kNone) {
      blocked_prev[blocked_next[i]] = blocked_prev[i];
    }
    blocker[i] = kNone;
    candidates.insert(i);
  };
  const auto update_convex = [&](Index i) {
    const char now = orient(points[prev[i]], points[i], points[next[i]]) > 0.0 ? 1 : 0;
    if (now == convex[i]) {
      return;
    }
    convex[i] = now;
    if (now == 0) {
      reflex_slot[i] = static_cast<Index>(reflex.size());
      reflex.push_back(i);
      return;
    }
    const Index slot = reflex_slot[i];
    reflex[slot] = reflex.back();
    reflex_slot[reflex[slot]] = slot;
    reflex.pop_back();
    reflex_slot[i] = kNone;
    while (first_blocked[i] != kNone) {
      unblock(first_blocked[i]);
    }
  };
  for (Index i = 0; i < n; ++i) {
    update_convex(i);
  }

  // Only a corner that is not strictly convex can lie inside an ear, so only those are tested.
  const auto is_ear = [&](Index i) {
    if (convex[i] == 0) {
      return false;
    }
    const Point2& a = points[prev[i]];
    const Point2& b = points[i];
    const Point2& c = points[next[i]];
    for (const Index j : reflex) {
      if (!same_point(points[j], a) && !same_point(points[j], b) && !same_point(points[j], c) &&
          in_triangle(points[j], a, b, c)) {
        blocker[i] = j;
        blocked_prev[i] = kNone;
        blocked_next[i] = first_blocked[j];
        if (first_blocked[j] != kNone) {
          blocked_prev[first_blocked[j]] = i;
        }
        first_blocked[j] = i;
        return false;
      }
    }
    return true;
  };

  const std::size_t first_new = out.size();
  Index remaining = n;
  Index current = 0;
  while (remaining > 3) {
    Index ear = candidates.next(current);
    for (;;) {
      if (ear == kNone) {
        ear = candidates.next(0);
      }
      if (ear == kNone) {
        // Every corner of the ring has been tested since the last clip, and none is an ear.
        out.resize(first_new);
        return false;
      }
      if (is_ear(ear)) {
        break;
      }
      candidates.erase(ear);
      ear = candidates.next(ear);
    }
    candidates.erase(ear);
    out.push_back({corners[prev[ear]], corners[ear], corners[next[ear]]});
    const Index before = prev[ear];
    const Index after = next[ear];
    next[before] = after;
    prev[after] = before;
    --remaining;
    for (const Index neighbour : {before, after}) {
      unblock(neighbour);
      candidates.insert(neighbour);
      update_convex(neighbour);
    }
    current = after;
  }
  if (convex[current] == 0) {
    out.resize(first_new);
    return false;
  }
  out.push_back({corners[prev[current]], corners[current], corners[next[current]]});
  return true;
}

}  // namespace

bool triangulate_polygon(std::span<const Vec3> positions, std::span<const VertexIndex> corners,
                         std::vector<Triangle>& out) {
  if (corners.size() < 3) {
    return false;
  }
  const Vec3 normal = newell_normal(positions, corners);
  if (!(squared_norm(normal) > 0.0)) {
    return false;
  }
  const std::vector<Point2> points = project(positions, corners, normal);
  if (corners.size() < std::numeric_limits<std::uint32_t>::max()) {
    return clip_ears<std::uint32_t>(points, corners, out);
  }
  return clip_ears<std::size_t>(points, corners, out);
}

}  // namespace mesh567
