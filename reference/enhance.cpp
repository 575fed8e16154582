#include "reference/enhance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/canonical_triangle.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/star_landing.hpp"
#include "core/numeric/surface_normals.hpp"
#include "core/numeric/surface_stars.hpp"
#include "core/numeric/tangential_step.hpp"

namespace mesh567::reference {
namespace {

using VH = Mesh::VertexHandle;

//! The guard (ALGORITHM.md 5.5): every face around v, with v at x and correspondence k and its other
//! corners at `current` and `correspondence`, is not degenerate, and stays upright if it was.
bool is_safe(const Mesh& mesh, VH v, const Vec3& x, VertexIndex k, const std::vector<Vec3>& current,
             const std::vector<VertexIndex>& correspondence, const std::vector<Vec3>& normals) {
  const VertexIndex moved = static_cast<VertexIndex>(v.idx());
  for (const Mesh::FaceHandle f : mesh.vf_range(v)) {
    Triangle t{};
    std::size_t corner = 0;
    for (const VH w : mesh.fv_range(f)) t[corner++] = static_cast<VertexIndex>(w.idx());
    t = canonical(t);
    std::array<Vec3, 3> after{};
    for (std::size_t i = 0; i < 3; ++i) after[i] = t[i] == moved ? x : current[t[i]];
    if (numeric::is_degenerate(after[0], after[1], after[2])) return false;
    const Vec3 direction_before =
        (normals[correspondence[t[0]]] + normals[correspondence[t[1]]]) + normals[correspondence[t[2]]];
    if (!numeric::faces_along(current[t[0]], current[t[1]], current[t[2]], direction_before)) continue;
    std::array<Vec3, 3> corner_normal{};
    for (std::size_t i = 0; i < 3; ++i) corner_normal[i] = normals[t[i] == moved ? k : correspondence[t[i]]];
    const Vec3 direction_after = (corner_normal[0] + corner_normal[1]) + corner_normal[2];
    if (!numeric::faces_along(after[0], after[1], after[2], direction_after)) return false;
  }
  return true;
}

}  // namespace

EnhanceResult enhance(Mesh& mesh, const InputSurface& input_surface, const EnhanceOptions& options) {
  if (!std::isfinite(options.speed) || options.iterations < 0) {
    throw std::invalid_argument("enhance: speed must be finite and iterations non-negative");
  }
  const std::vector<bool>& input_feature = input_surface.features();
  const std::size_t slots = mesh.n_vertices();
  std::vector<bool> fixed(slots, false);
  EnhanceResult result;
  for (const VH v : mesh.vertices()) {
    const std::size_t i = static_cast<std::size_t>(v.idx());
    if (i >= input_feature.size() || !input_feature[i]) continue;
    if (to_vec3(mesh.point(v)) != input_surface.positions()[i]) {
      throw std::invalid_argument("enhance: feature vertex " + std::to_string(i) +
                                  " is not at its input position (pin features during decimation)");
    }
    fixed[i] = true;
    ++result.fixed_vertices;
  }

  const numeric::SurfaceStars& stars = input_surface.stars();
  const std::vector<Vec3> normals = numeric::vertex_normals(stars);
  std::vector<VertexIndex> correspondence(slots, 0);
  for (const VH v : mesh.vertices()) {
    const std::size_t i = static_cast<std::size_t>(v.idx());
    correspondence[i] =
        fixed[i] ? static_cast<VertexIndex>(i) : numeric::land_near(stars, to_vec3(mesh.point(v))).corner;
  }

  // Every proposal is computed from the positions and correspondences at the start of the iteration
  // (Jacobi), so the visit order only matters in the acceptance pass, which is by ascending index.
  std::vector<Vec3> start(slots);
  std::vector<Vec3> accepted(slots);
  std::vector<Vec3> proposed(slots);
  std::vector<VertexIndex> proposed_correspondence(slots, 0);
  std::vector<VertexIndex> ring;
  std::size_t live_faces = 0;
  for ([[maybe_unused]] const Mesh::FaceHandle f : mesh.faces()) ++live_faces;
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
      const Vec3 relaxed = numeric::tangential_step(start[i], centroid, normals[correspondence[i]], options.speed);
      const numeric::StarLanding landing = numeric::land_on_star(stars, relaxed, correspondence[i]);
      proposed[i] = landing.point;
      proposed_correspondence[i] = landing.corner;
    }

    accepted = start;
    for (const VH v : mesh.vertices()) {
      const std::size_t i = static_cast<std::size_t>(v.idx());
      if (fixed[i]) continue;
      if (is_safe(mesh, v, proposed[i], proposed_correspondence[i], accepted, correspondence, normals)) {
        accepted[i] = proposed[i];
        correspondence[i] = proposed_correspondence[i];
        continue;
      }
      // Staying on the surface where the vertex already is: for a vertex that an earlier move put on the
      // input this is nearly no move, so the guard rarely has to leave it where it was.
      const numeric::StarLanding fallback = numeric::land_on_star(stars, accepted[i], correspondence[i]);
      if (is_safe(mesh, v, fallback.point, fallback.corner, accepted, correspondence, normals)) {
        accepted[i] = fallback.point;
        correspondence[i] = fallback.corner;
      } else {
        ++result.rejected_moves;
      }
    }
    for (const VH v : mesh.vertices()) {
      const std::size_t i = static_cast<std::size_t>(v.idx());
      if (!fixed[i]) mesh.set_point(v, to_point(accepted[i]));
    }
    ++result.iterations;
    if (options.on_progress) {
      options.on_progress({Stage::enhance, result.iterations, static_cast<std::size_t>(options.iterations), live_faces});
    }
  }
  return result;
}

}  // namespace mesh567::reference
