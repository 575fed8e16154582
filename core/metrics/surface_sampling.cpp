#include "core/metrics/surface_sampling.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/metrics/canonical_corners.hpp"
#include "core/metrics/soup_preconditions.hpp"
#include "core/numeric/face_geometry.hpp"

namespace mesh567::metrics {
namespace {

// r^2 samples of one triangle must stay countable and allocatable.
constexpr std::uint32_t kMaxResolution = 1u << 16;

struct EdgeUse {
  VertexIndex u;
  VertexIndex v;
  std::uint32_t resolution;
};

double triangle_area(const std::array<Vec3, 3>& c) { return 0.5 * norm(numeric::area_vector(c[0], c[1], c[2])); }

std::vector<std::uint32_t> resolutions(const TriangleSoup& soup, const SamplingOptions& options,
                                       std::vector<double>& areas) {
  const auto minimum = std::max<std::uint32_t>(
      1, static_cast<std::uint32_t>(std::ceil(std::sqrt(static_cast<double>(options.min_samples_per_triangle)))));
  areas.resize(soup.triangles.size());
  double total = 0.0;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    areas[f] = triangle_area(canonical_corners(soup, soup.triangles[f]));
    total += areas[f];
  }
  const double budget = static_cast<double>(options.face_sample_budget);
  std::vector<std::uint32_t> result(soup.triangles.size(), std::min(minimum, kMaxResolution));
  if (total <= 0.0) return result;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const double r = std::round(std::sqrt(budget * (areas[f] / total)));
    if (r > static_cast<double>(result[f])) {
      result[f] = r >= static_cast<double>(kMaxResolution) ? kMaxResolution : static_cast<std::uint32_t>(r);
    }
  }
  return result;
}

void add_face_samples(const std::array<Vec3, 3>& c, std::uint32_t r, double area, SurfaceSamples& out) {
  const Vec3 ab = c[1] - c[0];
  const Vec3 ac = c[2] - c[0];
  const double third = 1.0 / (3.0 * static_cast<double>(r));
  const double weight = area / (static_cast<double>(r) * static_cast<double>(r));
  const auto add = [&](std::uint32_t s3, std::uint32_t t3) {
    out.points.push_back(c[0] + (static_cast<double>(s3) * third) * ab + (static_cast<double>(t3) * third) * ac);
    out.weights.push_back(weight);
  };
  for (std::uint32_t i = 0; i < r; ++i) {
    for (std::uint32_t j = 0; i + j < r; ++j) {
      add(3 * i + 1, 3 * j + 1);                    // the sub-triangle pointing like the triangle
      if (i + j + 1 < r) add(3 * i + 2, 3 * j + 2);  // the one pointing the other way, above it
    }
  }
}

std::vector<EdgeUse> edges(const TriangleSoup& soup, const std::vector<std::uint32_t>& resolution) {
  std::vector<EdgeUse> uses;
  uses.reserve(3 * soup.triangles.size());
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    for (std::size_t k = 0; k < 3; ++k) {
      const VertexIndex a = t[k];
      const VertexIndex b = t[(k + 1) % 3];
      if (a != b) uses.push_back({std::min(a, b), std::max(a, b), resolution[f]});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.u < y.u || (x.u == y.u && (x.v < y.v || (x.v == y.v && x.resolution > y.resolution)));
  });
  // After the sort the first use of each edge carries its largest resolution.
  const auto last = std::unique(uses.begin(), uses.end(),
                                [](const EdgeUse& x, const EdgeUse& y) { return x.u == y.u && x.v == y.v; });
  uses.erase(last, uses.end());
  return uses;
}

}  // namespace

SurfaceSamples sample_surface(const TriangleSoup& soup, const SamplingOptions& options) {
  require_measurable(soup, "sample_surface");
  std::vector<double> areas;
  const std::vector<std::uint32_t> resolution = resolutions(soup, options, areas);
  const std::vector<EdgeUse> edge_list = edges(soup, resolution);

  std::vector<bool> referenced(soup.positions.size(), false);
  for (const Triangle& t : soup.triangles) {
    for (const VertexIndex v : t) referenced[v] = true;
  }

  std::size_t face_count = 0;
  for (const std::uint32_t r : resolution) face_count += static_cast<std::size_t>(r) * r;
  std::size_t edge_count = 0;
  for (const EdgeUse& e : edge_list) edge_count += std::max(options.min_samples_per_edge, e.resolution - 1);
  const auto vertex_count = static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), true));

  SurfaceSamples out;
  out.points.reserve(face_count + edge_count + vertex_count);
  out.weights.reserve(face_count + edge_count + vertex_count);
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    add_face_samples(canonical_corners(soup, soup.triangles[f]), resolution[f], areas[f], out);
    out.area += areas[f];
  }
  for (const EdgeUse& e : edge_list) {
    const Vec3& a = soup.positions[e.u];
    const Vec3 ab = soup.positions[e.v] - a;
    const std::uint32_t s = std::max(options.min_samples_per_edge, e.resolution - 1);
    const double step = 1.0 / (static_cast<double>(s) + 1.0);
    for (std::uint32_t k = 1; k <= s; ++k) {
      out.points.push_back(a + (static_cast<double>(k) * step) * ab);
      out.weights.push_back(0.0);
    }
  }
  for (std::size_t v = 0; v < soup.positions.size(); ++v) {
    if (!referenced[v]) continue;
    out.points.push_back(soup.positions[v]);
    out.weights.push_back(0.0);
  }
  out.face_samples = face_count;
  out.edge_samples = edge_count;
  out.vertex_samples = vertex_count;
  return out;
}

}  // namespace mesh567::metrics
