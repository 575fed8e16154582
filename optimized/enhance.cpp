#include "optimized/enhance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/numeric/face_geometry.hpp"
#include "core/numeric/star_landing.hpp"
#include "core/numeric/surface_normals.hpp"
#include "core/numeric/surface_stars.hpp"
#include "core/numeric/tangential_step.hpp"
#include "optimized/parallel_for.hpp"

namespace mesh567::optimized {
namespace {

// The fewest vertices worth a thread of their own: a proposal costs about half a microsecond and a first
// correspondence a few, starting a thread a few tens.
constexpr std::size_t kMinVerticesPerThread = 256;

// The guard (§5.5): every face around v, with v at x and correspondence k and its other corners at
// `current` and `correspondence`, is not degenerate, and stays upright if it was.
bool is_safe(const HalfEdgeMesh& mesh, Index v, const Vec3& x, VertexIndex k, const std::vector<Vec3>& current,
             const std::vector<VertexIndex>& correspondence, const std::vector<Vec3>& normals) {
  const Index first = mesh.out(v);
  Index h = first;
  do {
    Triangle t{v, mesh.tip(h), mesh.opposite(h)};
    h = mesh.rotate(h);
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    std::array<Vec3, 3> after{};
    for (std::size_t i = 0; i < 3; ++i) after[i] = t[i] == v ? x : current[t[i]];
    if (numeric::is_degenerate(after[0], after[1], after[2])) return false;
    const Vec3 direction_before =
        (normals[correspondence[t[0]]] + normals[correspondence[t[1]]]) + normals[correspondence[t[2]]];
    if (!numeric::faces_along(current[t[0]], current[t[1]], current[t[2]], direction_before)) continue;
    std::array<Vec3, 3> corner_normal{};
    for (std::size_t i = 0; i < 3; ++i) corner_normal[i] = normals[t[i] == v ? k : correspondence[t[i]]];
    const Vec3 direction_after = (corner_normal[0] + corner_normal[1]) + corner_normal[2];
    if (!numeric::faces_along(after[0], after[1], after[2], direction_after)) return false;
  } while (h != first);
  return true;
}

}  // namespace

EnhanceResult enhance(HalfEdgeMesh& mesh, const InputSurface& input_surface, const EnhanceOptions& options) {
  if (!std::isfinite(options.speed) || options.iterations < 0) {
    throw std::invalid_argument("enhance: speed must be finite and iterations non-negative");
  }
  const std::vector<bool>& input_feature = input_surface.features();
  const Index slots = mesh.vertex_slots();
  std::vector<bool> fixed(slots, false);
  EnhanceResult result;
  for (Index v = 0; v < slots; ++v) {
    if (!mesh.vertex_live(v) || v >= input_feature.size() || !input_feature[v]) continue;
    if (mesh.position(v) != input_surface.positions()[v]) {
      throw std::invalid_argument("enhance: feature vertex " + std::to_string(v) +
                                  " is not at its input position (pin features during decimation)");
    }
    fixed[v] = true;
    ++result.fixed_vertices;
  }

  const numeric::SurfaceStars& stars = input_surface.stars();
  const std::vector<Vec3> normals = numeric::vertex_normals(stars);
  std::vector<VertexIndex> correspondence(slots, 0);
  parallel_for(slots, options.threads, kMinVerticesPerThread, [&](std::size_t begin, std::size_t end) {
    for (auto v = static_cast<Index>(begin); v < end; ++v) {
      if (!mesh.vertex_live(v)) continue;
      correspondence[v] = fixed[v] ? v : numeric::land_near(stars, mesh.position(v)).corner;
    }
  });

  // Proposals come from the positions and correspondences at the start of the iteration (Jacobi), so
  // that they are computed in parallel; only the acceptance pass, sequential in ascending index, sees
  // earlier acceptances.
  std::vector<Vec3> start;
  std::vector<Vec3> accepted;
  std::vector<Vec3> proposed(slots);
  std::vector<VertexIndex> proposed_correspondence(slots, 0);
  const std::size_t live_faces = mesh.live_faces();
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    start = mesh.positions();
    parallel_for(slots, options.threads, kMinVerticesPerThread, [&](std::size_t begin, std::size_t end) {
      std::vector<Index> ring;
      for (auto v = static_cast<Index>(begin); v < end; ++v) {
        if (!mesh.vertex_live(v) || fixed[v]) continue;
        ring.clear();
        const Index first = mesh.out(v);
        Index h = first;
        do {
          ring.push_back(mesh.tip(h));
          h = mesh.rotate(h);
        } while (h != first);
        std::sort(ring.begin(), ring.end());
        Vec3 sum{};
        for (const Index w : ring) sum = sum + start[w];
        const Vec3 centroid = sum / static_cast<double>(ring.size());
        const Vec3 relaxed = numeric::tangential_step(start[v], centroid, normals[correspondence[v]], options.speed);
        const numeric::StarLanding landing = numeric::land_on_star(stars, relaxed, correspondence[v]);
        proposed[v] = landing.point;
        proposed_correspondence[v] = landing.corner;
      }
    });

    accepted = start;
    for (Index v = 0; v < slots; ++v) {
      if (!mesh.vertex_live(v) || fixed[v]) continue;
      if (is_safe(mesh, v, proposed[v], proposed_correspondence[v], accepted, correspondence, normals)) {
        accepted[v] = proposed[v];
        correspondence[v] = proposed_correspondence[v];
        continue;
      }
      const numeric::StarLanding fallback = numeric::land_on_star(stars, accepted[v], correspondence[v]);
      if (is_safe(mesh, v, fallback.point, fallback.corner, accepted, correspondence, normals)) {
        accepted[v] = fallback.point;
        correspondence[v] = fallback.corner;
      } else {
        ++result.rejected_moves;
      }
    }
    for (Index v = 0; v < slots; ++v) {
      if (mesh.vertex_live(v) && !fixed[v]) mesh.set_position(v, accepted[v]);
    }
    ++result.iterations;
    if (options.on_progress) {
      options.on_progress({Stage::enhance, result.iterations, static_cast<std::size_t>(options.iterations), live_faces});
    }
  }
  return result;
}

}  // namespace mesh567::optimized
