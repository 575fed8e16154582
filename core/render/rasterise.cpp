#include "core/render/rasterise.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mesh567::render {
namespace {

constexpr int kMaxSide = 16384;
constexpr Rgb kEdgeColour{35, 35, 35};
//! Half the drawn width of an edge line, in pixels.
constexpr double kEdgeHalfWidth = 0.6;
//! Light from the camera never leaves a face black: ambient share plus Lambert share.
constexpr double kAmbient = 0.3;

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

std::uint8_t scaled(std::uint8_t channel, double factor) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(channel * factor), 0L, 255L));
}

Rgb shaded(Rgb c, double factor) { return {scaled(c.r, factor), scaled(c.g, factor), scaled(c.b, factor)}; }

}  // namespace

Projection frame(const TriangleSoup& soup, const RenderOptions& options) {
  const double az = radians(options.view.azimuth_deg);
  const double el = radians(options.view.elevation_deg);
  Projection p;
  p.towards_camera = {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
  p.right = {std::cos(az), 0.0, -std::sin(az)};
  p.up = cross(p.towards_camera, p.right);
  double min_x = std::numeric_limits<double>::infinity();
  double max_x = -min_x;
  double min_y = min_x;
  double max_y = -min_x;
  for (const Triangle& t : soup.triangles) {
    for (const VertexIndex v : t) {
      const double x = dot(soup.positions[v], p.right);
      const double y = dot(soup.positions[v], p.up);
      min_x = std::min(min_x, x);
      max_x = std::max(max_x, x);
      min_y = std::min(min_y, y);
      max_y = std::max(max_y, y);
    }
  }
  const double border = options.margin * std::min(options.width, options.height);
  const double usable_w = options.width - options.inset_left - 2.0 * border;
  const double usable_h = options.height - 2.0 * border;
  const double extent_x = max_x - min_x;
  const double extent_y = max_y - min_y;
  const double sx = extent_x > 0.0 ? usable_w / extent_x : std::numeric_limits<double>::infinity();
  const double sy = extent_y > 0.0 ? usable_h / extent_y : std::numeric_limits<double>::infinity();
  p.scale = std::min(sx, sy);
  if (!std::isfinite(p.scale) || p.scale <= 0.0) p.scale = 1.0;
  p.offset_x = options.inset_left + 0.5 * (options.width - options.inset_left) - p.scale * 0.5 * (min_x + max_x);
  p.offset_y = 0.5 * options.height + p.scale * 0.5 * (min_y + max_y);
  return p;
}

Image rasterise(const TriangleSoup& soup, const SurfaceColours& colours, const RenderOptions& options) {
  if (options.width < 1 || options.height < 1 || options.width > kMaxSide || options.height > kMaxSide) {
    throw std::invalid_argument("rasterise: image size must be 1 to " + std::to_string(kMaxSide) + " on each side");
  }
  const bool per_vertex = !colours.per_vertex.empty();
  if (per_vertex == !colours.per_face.empty() || (per_vertex && colours.per_vertex.size() != soup.positions.size()) ||
      (!per_vertex && colours.per_face.size() != soup.triangles.size())) {
    throw std::invalid_argument("rasterise: need one colour per vertex or one per face");
  }
  Image image(options.width, options.height, options.background);
  if (soup.triangles.empty()) return image;
  const Projection projection = frame(soup, options);
  std::vector<double> depth(static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height),
                            -std::numeric_limits<double>::infinity());

  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    std::array<double, 3> x{};
    std::array<double, 3> y{};
    std::array<double, 3> z{};
    for (std::size_t c = 0; c < 3; ++c) {
      const Vec3& p = soup.positions[t[c]];
      x[c] = projection.screen_x(p);
      y[c] = projection.screen_y(p);
      z[c] = projection.depth(p);
    }
    // Twice the signed screen area; faces seen edge-on cover no pixel centre worth drawing.
    const double area2 = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if (std::abs(area2) < 1e-12) continue;
    const Vec3 normal = cross(soup.positions[t[1]] - soup.positions[t[0]], soup.positions[t[2]] - soup.positions[t[0]]);
    const double length = norm(normal);
    // Two-sided: a face turned away (an inverted face) is lit like its front, so it is seen, not black.
    const double lambert = length > 0.0 ? std::abs(dot(normal, projection.towards_camera)) / length : 0.0;
    const double light = options.shade ? kAmbient + (1.0 - kAmbient) * lambert : 1.0;
    std::array<double, 3> edge_length{};
    for (std::size_t c = 0; c < 3; ++c) {
      edge_length[c] = std::hypot(x[(c + 2) % 3] - x[(c + 1) % 3], y[(c + 2) % 3] - y[(c + 1) % 3]);
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({x[0], x[1], x[2]}))));
    const int x1 = std::min(options.width - 1, static_cast<int>(std::ceil(std::max({x[0], x[1], x[2]}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({y[0], y[1], y[2]}))));
    const int y1 = std::min(options.height - 1, static_cast<int>(std::ceil(std::max({y[0], y[1], y[2]}))));
    for (int py = y0; py <= y1; ++py) {
      const double cy = py + 0.5;
      for (int px = x0; px <= x1; ++px) {
        const double cx = px + 0.5;
        // Barycentric weight of corner c: the signed area opposite it over the whole.
        std::array<double, 3> w{};
        for (std::size_t c = 0; c < 3; ++c) {
          const std::size_t a = (c + 1) % 3;
          const std::size_t b = (c + 2) % 3;
          w[c] = ((x[b] - x[a]) * (cy - y[a]) - (cx - x[a]) * (y[b] - y[a])) / area2;
        }
        // A small tolerance closes the cracks rounding would leave along shared edges.
        if (w[0] < -1e-9 || w[1] < -1e-9 || w[2] < -1e-9) continue;
        const double d = w[0] * z[0] + w[1] * z[1] + w[2] * z[2];
        const std::size_t pixel =
            static_cast<std::size_t>(py) * static_cast<std::size_t>(options.width) + static_cast<std::size_t>(px);
        if (!(d > depth[pixel])) continue;
        depth[pixel] = d;
        bool on_edge = false;
        if (options.edges) {
          for (std::size_t c = 0; c < 3; ++c) {
            // w[c] is the distance to the opposite edge over the height on it: height = |area2| / length.
            if (edge_length[c] > 0.0 && w[c] * std::abs(area2) / edge_length[c] < kEdgeHalfWidth) on_edge = true;
          }
        }
        Rgb colour;
        if (on_edge) {
          colour = kEdgeColour;
        } else if (per_vertex) {
          std::size_t nearest = 0;
          if (w[1] > w[nearest]) nearest = 1;
          if (w[2] > w[nearest]) nearest = 2;
          colour = shaded(colours.per_vertex[t[nearest]], light);
        } else {
          colour = shaded(colours.per_face[f], light);
        }
        image.set(px, py, colour);
      }
    }
  }
  return image;
}

}  // namespace mesh567::render
