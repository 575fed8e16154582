#include "core/numeric/surface_stars.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "core/canonical_triangle.hpp"
#include "core/numeric/closest_point.hpp"

namespace mesh567::numeric {
namespace {

std::vector<Vec3> referenced_positions(const TriangleSoup& surface, std::vector<VertexIndex>& referenced) {
  std::vector<bool> used(surface.positions.size(), false);
  for (const Triangle& t : surface.triangles) {
    for (const VertexIndex v : t) used[v] = true;
  }
  std::vector<Vec3> points;
  for (std::size_t j = 0; j < used.size(); ++j) {
    if (!used[j]) continue;
    referenced.push_back(static_cast<VertexIndex>(j));
    points.push_back(surface.positions[j]);
  }
  return points;
}

}  // namespace

SurfaceStars::SurfaceStars(const TriangleSoup& surface)
    : positions_(surface.positions), grid_(referenced_positions(surface, referenced_)) {
  const std::size_t n = positions_.size();
  std::vector<std::pair<Triangle, Triangle>> faces;  // (sorted, canonical)
  faces.reserve(surface.triangles.size());
  for (const Triangle& t : surface.triangles) faces.emplace_back(sorted(t), canonical(t));
  std::sort(faces.begin(), faces.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
  triangle_offset_.assign(n + 1, 0);
  for (const auto& face : faces) {
    for (const VertexIndex v : face.second) ++triangle_offset_[v + 1];
  }
  for (std::size_t v = 0; v < n; ++v) triangle_offset_[v + 1] += triangle_offset_[v];
  triangles_.resize(triangle_offset_[n]);
  std::vector<std::size_t> fill(triangle_offset_.begin(), triangle_offset_.end() - 1);
  for (const auto& face : faces) {
    for (const VertexIndex v : face.second) triangles_[fill[v]++] = face.second;
  }
  neighbour_offset_.assign(n + 1, 0);
  std::vector<VertexIndex> ring;
  for (std::size_t v = 0; v < n; ++v) {
    ring.clear();
    for (const Triangle& t : triangles(static_cast<VertexIndex>(v))) {
      for (const VertexIndex w : t) {
        if (w != v) ring.push_back(w);
      }
    }
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    neighbours_.insert(neighbours_.end(), ring.begin(), ring.end());
    neighbour_offset_[v + 1] = neighbours_.size();
  }
}

SurfaceStars::Projection SurfaceStars::project(const Vec3& q, VertexIndex j) const {
  return project_avoiding(q, j, std::numeric_limits<VertexIndex>::max());
}

SurfaceStars::Projection SurfaceStars::project_avoiding(const Vec3& q, VertexIndex j, VertexIndex avoided) const {
  Projection best{Vec3{}, std::numeric_limits<double>::infinity()};
  for (const Triangle& t : triangles(j)) {
    if (t[0] == avoided || t[1] == avoided || t[2] == avoided) continue;
    const Vec3 point = closest_point_on_triangle(q, positions_[t[0]], positions_[t[1]], positions_[t[2]]);
    const double distance2 = squared_norm(q - point);
    if (distance2 < best.distance2) best = {point, distance2};
  }
  return best;
}

SurfaceStars::Nearest SurfaceStars::nearest_in_star(VertexIndex j, const Vec3& p) const {
  Nearest best{j, squared_norm(positions_[j] - p)};
  for (const VertexIndex w : neighbours(j)) {
    const double distance2 = squared_norm(positions_[w] - p);
    if (distance2 < best.distance2 || (distance2 == best.distance2 && w < best.vertex)) best = {w, distance2};
  }
  return best;
}

SurfaceStars::Landing SurfaceStars::land(const Vec3& q, VertexIndex ca, VertexIndex cb) const {
  // Neighbours often share their nearest input vertex; then the second star is the first, which wins ties.
  if (ca == cb) {
    const Vec3 p = project(q, ca).point;
    return {p, nearest_in_star(ca, p).vertex};
  }
  const Projection from_a = project(q, ca);
  // A triangle of both stars is at least from_a.distance2 away, so it cannot give the strictly nearer
  // point that B needs to win; skipping it changes neither the winner nor its point.
  const Projection from_b = project_avoiding(q, cb, ca);
  const Vec3 p = from_b.distance2 < from_a.distance2 ? from_b.point : from_a.point;
  const Nearest near_a = nearest_in_star(ca, p);
  const Nearest near_b = nearest_in_star(cb, p);
  const bool b_nearer =
      near_b.distance2 < near_a.distance2 || (near_b.distance2 == near_a.distance2 && near_b.vertex < near_a.vertex);
  return {p, b_nearer ? near_b.vertex : near_a.vertex};
}

VertexIndex SurfaceStars::nearest_star_vertex(const Vec3& q) const { return referenced_[grid_.nearest(q)]; }

}  // namespace mesh567::numeric
