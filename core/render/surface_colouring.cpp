#include "core/render/surface_colouring.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/crease_vertices.hpp"
#include "core/feature_vertices.hpp"
#include "core/vertex_valences.hpp"

namespace mesh567::render {
namespace {

constexpr Rgb kPlain{205, 205, 205};
constexpr Rgb kFixedFeature{220, 40, 30};
constexpr Rgb kSlidingFeature{245, 150, 30};
constexpr Rgb kTipFeature{240, 210, 40};

Rgb mix(Rgb a, Rgb b, double t) {
  const auto channel = [t](std::uint8_t p, std::uint8_t q) {
    return static_cast<std::uint8_t>(std::lround(p + t * (q - p)));
  };
  return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

double corner_angle(const Vec3& at, const Vec3& p, const Vec3& q) {
  const Vec3 u = p - at;
  const Vec3 v = q - at;
  return std::atan2(norm(cross(u, v)), dot(u, v));
}

}  // namespace

SurfaceColours valence_colours(const TriangleSoup& soup) {
  const std::vector<int> valence = vertex_valences(soup);
  SurfaceColours colours;
  colours.per_vertex.reserve(valence.size());
  for (const int v : valence) colours.per_vertex.push_back(kValenceClasses[valence_class(v)].colour);
  return colours;
}

SurfaceColours feature_colours(const TriangleSoup& soup, double rigidity) {
  const std::vector<bool> features = feature_vertices(soup, rigidity);
  const CreaseAnalysis creases = crease_analysis(soup, rigidity, features);
  SurfaceColours colours;
  colours.per_vertex.reserve(features.size());
  for (std::size_t v = 0; v < features.size(); ++v) {
    colours.per_vertex.push_back(!features[v]           ? kPlain
                                 : creases.creases[v]   ? kSlidingFeature
                                 : creases.tips[v]      ? kTipFeature
                                                        : kFixedFeature);
  }
  return colours;
}

SurfaceColours quality_colours(const TriangleSoup& soup) {
  constexpr Rgb red{215, 30, 30};
  constexpr Rgb yellow{240, 205, 40};
  constexpr Rgb green{50, 170, 80};
  SurfaceColours colours;
  colours.per_face.reserve(soup.triangles.size());
  for (const Triangle& t : soup.triangles) {
    const Vec3& a = soup.positions[t[0]];
    const Vec3& b = soup.positions[t[1]];
    const Vec3& c = soup.positions[t[2]];
    const double smallest = std::min({corner_angle(a, b, c), corner_angle(b, c, a), corner_angle(c, a, b)});
    const double share = std::clamp(smallest / (std::numbers::pi / 3.0), 0.0, 1.0);
    colours.per_face.push_back(share < 0.5 ? mix(red, yellow, 2.0 * share) : mix(yellow, green, 2.0 * share - 1.0));
  }
  return colours;
}

SurfaceColours plain_colours(const TriangleSoup& soup) {
  SurfaceColours colours;
  colours.per_face.assign(soup.triangles.size(), kPlain);
  return colours;
}

}  // namespace mesh567::render
