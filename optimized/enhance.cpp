#include "optimized/enhance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/numeric/face_geometry.hpp"
#include "core/numeric/surface_stars.hpp"
#include "core/validate.hpp"
#include "optimized/parallel_for.hpp"

namespace mesh567::optimized {
namespace {

// The fewest vertices worth a thread of their own: a proposal costs about half a microsecond and a first
// correspondence a few, starting a thread a few tens.
constexpr std::size_t kMinVerticesPerThread = 256;

// The fold guard (§5.5): every face around v, with v at x and its other corners at `current`, is not
// degenerate and keeps a positive dot product with its area vector at `current`.
bool is_safe(const HalfEdgeMesh& mesh, Index v, const Vec3& x, const std::vector<Vec3>& current) {
  const Index first = mesh.out(v);
  Index h = first;
  do {
    const Index a = mesh.tip(h);
    const Index b = mesh.opposite(h);
    h = mesh.rotate(h);
    Triangle t{v, a, b};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    std::array<Vec3, 3> after{};
    for (std::size_t i = 0; i < 3; ++i) after[i] = t[i] == v ? x : current[t[i]];
    if (numeric::is_degenerate(after[0], after[1], after[2])) return false;
    const Vec3 before = numeric::area_vector(current[t[0]], current[t[1]], current[t[2]]);
    if (!(dot(numeric::area_vector(after[0], after[1], after[2]), before) > 0.0)) return false;
  } while (h != first);
  return true;
}

}  // namespace

EnhanceResult enhance(HalfEdgeMesh& mesh, const TriangleSoup& input_surface, const EnhanceOptions& options) {
  if (!std::isfinite(options.speed) || !std::isfinite(options.rigidity) || options.iterations < 0) {
    throw std::invalid_argument("enhance: speed and rigidity must be finite and iterations non-negative");
  }
  const ValidationReport report = validate(input_surface);
  if (!report.valid) throw std::invalid_argument("enhance: input surface: " + report.problems.front());
  const std::vector<bool> input_feature = feature_vertices(input_surface, options.rigidity);
  const Index slots = mesh.vertex_slots();
  std::vector<bool> fixed(slots, false);
  EnhanceResult result;
  for (Index v = 0; v < slots; ++v) {
    if (!mesh.vertex_live(v) || v >= input_feature.size() || !input_feature[v]) continue;
    if (mesh.position(v) != input_surface.positions[v]) {
      throw std::invalid_argument("enhance: feature vertex " + std::to_string(v) +
                                  " is not at its input position (pin features during decimation)");
    }
    fixed[v] = true;
    ++result.fixed_vertices;
  }

  const numeric::SurfaceStars stars(input_surface);
  std::vector<VertexIndex> correspondence(slots, 0);
  parallel_for(slots, options.threads, kMinVerticesPerThread, [&](std::size_t begin, std::size_t end) {
    for (auto v = static_cast<Index>(begin); v < end; ++v) {
      if (mesh.vertex_live(v) && !fixed[v]) correspondence[v] = stars.nearest_star_vertex(mesh.position(v));
    }
  });

  // Proposals come from the positions at the start of the iteration (Jacobi), so that each is a
  // function of `start` and `correspondence` alone and they are computed in parallel; only the
  // acceptance pass, sequential in ascending index, sees earlier acceptances.
  std::vector<Vec3> start;
  std::vector<Vec3> accepted;
  std::vector<Vec3> proposed(slots);
  std::vector<VertexIndex> proposed_correspondence(slots, 0);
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
        const Vec3& p = start[v];
        const Vec3 relaxed = p + options.speed * (centroid - p);
        proposed[v] = stars.project(relaxed, correspondence[v]).point;
        proposed_correspondence[v] = stars.nearest_in_star(correspondence[v], proposed[v]).vertex;
      }
    });

    accepted = start;
    for (Index v = 0; v < slots; ++v) {
      if (!mesh.vertex_live(v) || fixed[v]) continue;
      if (is_safe(mesh, v, proposed[v], accepted)) {
        accepted[v] = proposed[v];
        correspondence[v] = proposed_correspondence[v];
        continue;
      }
      const Vec3 fallback = stars.project(accepted[v], correspondence[v]).point;
      if (is_safe(mesh, v, fallback, accepted)) {
        accepted[v] = fallback;
        correspondence[v] = stars.nearest_in_star(correspondence[v], fallback).vertex;
      } else {
        ++result.rejected_moves;
      }
    }
    for (Index v = 0; v < slots; ++v) {
      if (mesh.vertex_live(v) && !fixed[v]) mesh.set_position(v, accepted[v]);
    }
    ++result.iterations;
  }
  return result;
}

}  // namespace mesh567::optimized
