#include "optimized/enhance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/canonical_triangle.hpp"
#include "core/numeric/closest_point.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/nearest_vertex.hpp"
#include "core/validate.hpp"
#include "optimized/parallel_for.hpp"

namespace mesh567::optimized {
namespace {

// The fewest vertices worth a thread of their own: a proposal costs about half a microsecond and a first
// correspondence a few, starting a thread a few tens.
constexpr std::size_t kMinVerticesPerThread = 256;

// §5.3 in compressed rows: each input vertex's triangles (canonical corners, ascending sorted triples)
// and neighbours (ascending).
struct InputStars {
  std::vector<std::size_t> triangle_offset;
  std::vector<Triangle> triangles;
  std::vector<std::size_t> neighbour_offset;
  std::vector<VertexIndex> neighbours;

  explicit InputStars(const TriangleSoup& soup) {
    const std::size_t n = soup.positions.size();
    std::vector<std::pair<Triangle, Triangle>> faces;  // (sorted, canonical)
    faces.reserve(soup.triangles.size());
    for (const Triangle& t : soup.triangles) faces.emplace_back(sorted(t), canonical(t));
    std::sort(faces.begin(), faces.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
    triangle_offset.assign(n + 1, 0);
    for (const auto& [key, t] : faces) {
      for (const VertexIndex v : t) ++triangle_offset[v + 1];
    }
    for (std::size_t v = 0; v < n; ++v) triangle_offset[v + 1] += triangle_offset[v];
    triangles.resize(triangle_offset[n]);
    std::vector<std::size_t> fill(triangle_offset.begin(), triangle_offset.end() - 1);
    for (const auto& [key, t] : faces) {
      for (const VertexIndex v : t) triangles[fill[v]++] = t;
    }
    neighbour_offset.assign(n + 1, 0);
    std::vector<VertexIndex> ring;
    for (std::size_t v = 0; v < n; ++v) {
      ring.clear();
      for (std::size_t k = triangle_offset[v]; k < triangle_offset[v + 1]; ++k) {
        for (const VertexIndex w : triangles[k]) {
          if (w != v) ring.push_back(w);
        }
      }
      std::sort(ring.begin(), ring.end());
      ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
      neighbours.insert(neighbours.end(), ring.begin(), ring.end());
      neighbour_offset[v + 1] = neighbours.size();
    }
  }

  //! The closest point to q on the star triangles of input vertex c, the earlier triangle on a tie.
  Vec3 project(const Vec3& q, VertexIndex c, const std::vector<Vec3>& input) const {
    Vec3 best{};
    double best_distance2 = std::numeric_limits<double>::infinity();
    for (std::size_t k = triangle_offset[c]; k < triangle_offset[c + 1]; ++k) {
      const Triangle& t = triangles[k];
      const Vec3 point = numeric::closest_point_on_triangle(q, input[t[0]], input[t[1]], input[t[2]]);
      const double distance2 = squared_norm(q - point);
      if (distance2 < best_distance2) {
        best = point;
        best_distance2 = distance2;
      }
    }
    return best;
  }

  //! Among c and then its neighbours, the input vertex nearest to p, the smaller index on a tie.
  VertexIndex nearest_in_star(VertexIndex c, const Vec3& p, const std::vector<Vec3>& input) const {
    VertexIndex best = c;
    double best_distance2 = squared_norm(input[c] - p);
    for (std::size_t k = neighbour_offset[c]; k < neighbour_offset[c + 1]; ++k) {
      const VertexIndex w = neighbours[k];
      const double distance2 = squared_norm(input[w] - p);
      if (distance2 < best_distance2 || (distance2 == best_distance2 && w < best)) {
        best = w;
        best_distance2 = distance2;
      }
    }
    return best;
  }
};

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

  const InputStars stars(input_surface);
  const std::vector<Vec3>& input = input_surface.positions;
  std::vector<VertexIndex> correspondence(slots, 0);
  {
    // A vertex no input face uses has no triangles to project onto, so it is never a correspondence.
    std::vector<VertexIndex> referenced;
    std::vector<Vec3> points;
    for (std::size_t j = 0; j < input.size(); ++j) {
      if (stars.triangle_offset[j] == stars.triangle_offset[j + 1]) continue;
      referenced.push_back(static_cast<VertexIndex>(j));
      points.push_back(input[j]);
    }
    const numeric::NearestVertexGrid grid(std::move(points));
    parallel_for(slots, options.threads, kMinVerticesPerThread, [&](std::size_t begin, std::size_t end) {
      for (auto v = static_cast<Index>(begin); v < end; ++v) {
        if (mesh.vertex_live(v) && !fixed[v]) correspondence[v] = referenced[grid.nearest(mesh.position(v))];
      }
    });
  }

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
        proposed[v] = stars.project(relaxed, correspondence[v], input);
        proposed_correspondence[v] = stars.nearest_in_star(correspondence[v], proposed[v], input);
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
      const Vec3 fallback = stars.project(accepted[v], correspondence[v], input);
      if (is_safe(mesh, v, fallback, accepted)) {
        accepted[v] = fallback;
        correspondence[v] = stars.nearest_in_star(correspondence[v], fallback, input);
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
