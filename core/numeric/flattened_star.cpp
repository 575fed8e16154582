#include "core/numeric/flattened_star.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace mesh567::numeric {
namespace {

constexpr double kTwoPi = 6.283185307179586;

Sector in_sector(std::size_t j, const Vec2& u, const Vec2& a, const Vec2& b) {
  const double d = a.x * b.y - a.y * b.x;
  return {j, (u.x * b.y - u.y * b.x) / d, (a.x * u.y - a.y * u.x) / d};
}

}  // namespace

std::vector<Vec2> unfolded_ring(const Vec3& pivot, std::span<const Vec3> ring) {
  const std::size_t n = ring.size();
  std::vector<double> corner(n);
  double total = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const Vec3 e = ring[j] - pivot;
    const Vec3 f = ring[(j + 1) % n] - pivot;
    corner[j] = std::atan2(norm(cross(e, f)), dot(e, f));
    total = total + corner[j];
  }
  if (!(total > 0.0)) return {};
  std::vector<Vec2> plane(n);
  double turned = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double radius = norm(ring[j] - pivot);
    if (!(radius > 0.0) || !(2.0 * corner[j] < total)) return {};
    const double t = (turned * kTwoPi) / total;
    plane[j] = {radius * std::cos(t), radius * std::sin(t)};
    turned = turned + corner[j];
  }
  return plane;
}

std::vector<Vec2> regular_ring(std::size_t ring_size) {
  std::vector<Vec2> plane(ring_size);
  for (std::size_t j = 0; j < ring_size; ++j) {
    const double t = (kTwoPi * static_cast<double>(j)) / static_cast<double>(ring_size);
    plane[j] = {std::cos(t), std::sin(t)};
  }
  return plane;
}

std::vector<Vec2> relax_in_plane(const std::vector<std::vector<StarVertex>>& neighbours, std::span<const Vec2> ring_plane,
                                 double alpha, int iterations) {
  std::vector<Vec2> current(neighbours.size());
  std::vector<Vec2> next(neighbours.size());
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t i = 0; i < neighbours.size(); ++i) {
      Vec2 sum{alpha * current[i].x, alpha * current[i].y};
      for (const StarVertex& q : neighbours[i]) {
        const Vec2 w = q.kind == StarVertex::Kind::pivot ? Vec2{}
                       : q.kind == StarVertex::Kind::ring ? ring_plane[q.index]
                                                          : current[q.index];
        sum = {sum.x + w.x, sum.y + w.y};
      }
      const double weight = alpha + static_cast<double>(neighbours[i].size());
      next[i] = {sum.x / weight, sum.y / weight};
    }
    current.swap(next);
  }
  return current;
}

double Sector::least() const { return std::min({ring_j, ring_next, (1.0 - ring_j) - ring_next}); }

FlattenedStar::FlattenedStar(const Vec3& pivot, std::span<const Vec3> ring)
    : pivot_(pivot), ring_(ring), unfolded_(unfolded_ring(pivot, ring)), regular_(regular_ring(ring.size())) {}

Sector FlattenedStar::locate(const Vec2& u, std::span<const Vec2> plane) {
  const std::size_t n = plane.size();
  Sector best = in_sector(0, u, plane[0], plane[1 % n]);
  for (std::size_t j = 1; j < n && best.least() < 0.0; ++j) {
    const Sector s = in_sector(j, u, plane[j], plane[(j + 1) % n]);
    if (s.least() > best.least()) best = s;
  }
  return best;
}

Vec3 FlattenedStar::lift(const Sector& s) const {
  const Vec3& a = ring_[s.index];
  const Vec3& b = ring_[(s.index + 1) % ring_.size()];
  return (pivot_ + s.ring_j * (a - pivot_)) + s.ring_next * (b - pivot_);
}

FlattenedStar::Relaxed FlattenedStar::relax(const std::vector<std::vector<StarVertex>>& neighbours, double alpha,
                                            int iterations) const {
  const auto attempt = [&](std::span<const Vec2> plane, bool must_hold) -> std::optional<Relaxed> {
    Relaxed out{plane, relax_in_plane(neighbours, plane, alpha, iterations), {}};
    out.positions.reserve(out.in_plane.size());
    for (const Vec2& u : out.in_plane) {
      const Sector s = locate(u, plane);
      if (must_hold && s.least() < 0.0) return std::nullopt;
      out.positions.push_back(lift(s));
    }
    return out;
  };
  if (!unfolded_.empty()) {
    if (std::optional<Relaxed> relaxed = attempt(unfolded_, true)) return *std::move(relaxed);
  }
  return *attempt(regular_, false);
}

}  // namespace mesh567::numeric
