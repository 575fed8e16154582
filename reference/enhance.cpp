#include "reference/enhance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/canonical_triangle.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/surface_stars.hpp"
#include "core/validate.hpp"

namespace mesh567::reference {
namespace {

using VH = Mesh::VertexHandle;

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

  const numeric::SurfaceStars stars(input_surface);
  std::vector<VertexIndex> correspondence(slots, 0);
  for (const VH v : mesh.vertices()) {
    const std::size_t i = static_cast<std::size_t>(v.idx());
    if (!fixed[i]) correspondence[i] = stars.nearest_star_vertex(to_vec3(mesh.point(v)));
  }

  // Every proposal is computed from the positions at the start of the iteration (Jacobi), so the
  // visit order only matters in the acceptance pass, which is by ascending index.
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
      proposed[i] = stars.project(relaxed, correspondence[i]).point;
      proposed_correspondence[i] = stars.nearest_in_star(correspondence[i], proposed[i]).vertex;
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
      const Vec3 fallback = stars.project(accepted[i], correspondence[i]).point;
      if (is_safe(mesh, v, fallback, accepted)) {
        accepted[i] = fallback;
        correspondence[i] = stars.nearest_in_star(correspondence[i], fallback).vertex;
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
