#include "reference/enhance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/canonical_triangle.hpp"
#include "core/numeric/closest_point.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/nearest_vertex.hpp"
#include "core/validate.hpp"

namespace mesh567::reference {
namespace {

using VH = Mesh::VertexHandle;

//! The input surface seen from its vertices: the incident triangles (canonical corners, in ascending
//! order of their sorted corner triples) and the neighbours (ascending) of every input vertex.
struct InputStars {
  std::vector<std::vector<Triangle>> triangles;
  std::vector<std::vector<VertexIndex>> neighbours;

  explicit InputStars(const TriangleSoup& soup)
      : triangles(soup.positions.size()), neighbours(soup.positions.size()) {
    std::vector<Triangle> faces;
    for (const Triangle& t : soup.triangles) faces.push_back(canonical(t));
    std::sort(faces.begin(), faces.end(), [](const Triangle& l, const Triangle& r) { return sorted(l) < sorted(r); });
    for (const Triangle& t : faces) {
      for (std::size_t i = 0; i < 3; ++i) {
        triangles[t[i]].push_back(t);
        neighbours[t[i]].push_back(t[(i + 1) % 3]);
        neighbours[t[i]].push_back(t[(i + 2) % 3]);
      }
    }
    for (auto& n : neighbours) {
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
    }
  }
};

//! The closest point to q on the triangles of `star`, the earlier triangle on a tie of squared distance.
Vec3 project(const Vec3& q, const std::vector<Triangle>& star, const std::vector<Vec3>& positions) {
  Vec3 best{};
  double best_distance2 = std::numeric_limits<double>::infinity();
  for (const Triangle& t : star) {
    const Vec3 c = numeric::closest_point_on_triangle(q, positions[t[0]], positions[t[1]], positions[t[2]]);
    const double distance2 = squared_norm(q - c);
    if (distance2 < best_distance2) {
      best = c;
      best_distance2 = distance2;
    }
  }
  return best;
}

//! Among input vertex c and then its neighbours, the one nearest to p, the smaller index on a tie.
VertexIndex nearest_in_star(VertexIndex c, const Vec3& p, const InputStars& stars, const std::vector<Vec3>& positions) {
  VertexIndex best = c;
  double best_distance2 = squared_norm(positions[c] - p);
  for (const VertexIndex w : stars.neighbours[c]) {
    const double distance2 = squared_norm(positions[w] - p);
    if (distance2 < best_distance2 || (distance2 == best_distance2 && w < best)) {
      best = w;
      best_distance2 = distance2;
    }
  }
  return best;
}

//! The fold guard: true when every face around v, with v at x and its other corners at `current`,
//! is not degenerate and its area vector has a positive dot product with the one it has at `current`.
bool is_safe(const Mesh& mesh, VH v, const Vec3& x, const std::vector<Vec3>& current) {
  const VertexIndex moved = static_cast<VertexIndex>(v.idx());
  for (const Mesh::FaceHandle f : mesh.vf_range(v)) {
    Triangle t{};
    std::size_t k = 0;
    for (const VH corner : mesh.fv_range(f)) t[k++] = static_cast<VertexIndex>(corner.idx());
    t = canonical(t);
    std::array<Vec3, 3> after{};
    for (std::size_t i = 0; i < 3; ++i) after[i] = t[i] == moved ? x : current[t[i]];
    if (numeric::is_degenerate(after[0], after[1], after[2])) return false;
    const Vec3 before = numeric::area_vector(current[t[0]], current[t[1]], current[t[2]]);
    if (!(dot(numeric::area_vector(after[0], after[1], after[2]), before) > 0.0)) return false;
  }
  return true;
}

}  // namespace

EnhanceResult enhance(Mesh& mesh, const TriangleSoup& input_surface, const EnhanceOptions& options) {
  if (!std::isfinite(options.speed) || !std::isfinite(options.rigidity) || options.iterations < 0) {
    throw std::invalid_argument("enhance: speed and rigidity must be finite and iterations non-negative");
  }
  const ValidationReport report = validate(input_surface);
  if (!report.valid) throw std::invalid_argument("enhance: input surface: " + report.problems.front());
  const std::vector<bool> input_feature = feature_vertices(input_surface, options.rigidity);
  const std::size_t slots = mesh.n_vertices();
  std::vector<bool> fixed(slots, false);
  EnhanceResult result;
  for (const VH v : mesh.vertices()) {
    const std::size_t i = static_cast<std::size_t>(v.idx());
    if (i >= input_feature.size() || !input_feature[i]) continue;
    if (to_vec3(mesh.point(v)) != input_surface.positions[i]) {
      throw std::invalid_argument("enhance: feature vertex " + std::to_string(i) +
                                  " is not at its input position (pin features during decimation)");
    }
    fixed[i] = true;
    ++result.fixed_vertices;
  }

  const InputStars stars(input_surface);
  std::vector<VertexIndex> correspondence(slots, 0);
  {
    // A vertex no input face uses has no triangles to project onto, so it is never a correspondence.
    std::vector<VertexIndex> referenced;
    std::vector<Vec3> points;
    for (std::size_t j = 0; j < input_surface.positions.size(); ++j) {
      if (stars.triangles[j].empty()) continue;
      referenced.push_back(static_cast<VertexIndex>(j));
      points.push_back(input_surface.positions[j]);
    }
    const numeric::NearestVertexGrid grid(std::move(points));
    for (const VH v : mesh.vertices()) {
      const std::size_t i = static_cast<std::size_t>(v.idx());
      if (!fixed[i]) correspondence[i] = referenced[grid.nearest(to_vec3(mesh.point(v)))];
    }
  }

  // Every proposal is computed from the positions at the start of the iteration (Jacobi), so the
  // visit order only matters in the acceptance pass, which is by ascending index.
  const std::vector<Vec3>& input_positions = input_surface.positions;
  std::vector<Vec3> start(slots);
  std::vector<Vec3> accepted(slots);
  std::vector<Vec3> proposed(slots);
  std::vector<VertexIndex> proposed_correspondence(slots, 0);
  std::vector<VertexIndex> ring;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    for (const VH v : mesh.vertices()) start[static_cast<std::size_t>(v.idx())] = to_vec3(mesh.point(v));
    for (const VH v : mesh.vertices()) {
      const std::size_t i = static_cast<std::size_t>(v.idx());
      if (fixed[i]) continue;
      ring.clear();
      for (const VH w : mesh.vv_range(v)) ring.push_back(static_cast<VertexIndex>(w.idx()));
      std::sort(ring.begin(), ring.end());
      Vec3 sum{};
      for (const VertexIndex w : ring) sum = sum + start[w];
      const Vec3 centroid = sum / static_cast<double>(ring.size());
      const Vec3& p = start[i];
      const Vec3 relaxed = p + options.speed * (centroid - p);
      proposed[i] = project(relaxed, stars.triangles[correspondence[i]], input_positions);
      proposed_correspondence[i] = nearest_in_star(correspondence[i], proposed[i], stars, input_positions);
    }

    accepted = start;
    for (const VH v : mesh.vertices()) {
      const std::size_t i = static_cast<std::size_t>(v.idx());
      if (fixed[i]) continue;
      if (is_safe(mesh, v, proposed[i], accepted)) {
        accepted[i] = proposed[i];
        correspondence[i] = proposed_correspondence[i];
        continue;
      }
      // Staying on the surface where the vertex already is: for a vertex that an earlier move put on the
      // input this is nearly no move, so the guard rarely has to leave it where it was.
      const Vec3 fallback = project(accepted[i], stars.triangles[correspondence[i]], input_positions);
      if (is_safe(mesh, v, fallback, accepted)) {
        accepted[i] = fallback;
        correspondence[i] = nearest_in_star(correspondence[i], fallback, stars, input_positions);
      } else {
        ++result.rejected_moves;
      }
    }
    for (const VH v : mesh.vertices()) {
      const std::size_t i = static_cast<std::size_t>(v.idx());
      if (!fixed[i]) mesh.set_point(v, to_point(accepted[i]));
    }
    ++result.iterations;
  }
  return result;
}

}  // namespace mesh567::reference
