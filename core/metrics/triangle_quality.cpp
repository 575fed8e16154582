#include "core/metrics/triangle_quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <nlohmann/json.hpp>

#include "core/metrics/canonical_corners.hpp"
#include "core/metrics/inverted_face.hpp"
#include "core/metrics/soup_preconditions.hpp"
#include "core/numeric/face_geometry.hpp"

namespace mesh567::metrics {
namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

double angle_deg(const Vec3& u, const Vec3& v) { return std::atan2(norm(cross(u, v)), dot(u, v)) * kDegreesPerRadian; }

struct FaceShape {
  double min_angle_deg;
  double aspect_ratio;
};

FaceShape shape(const std::array<Vec3, 3>& c) {
  const Vec3 e0 = c[1] - c[0];
  const Vec3 e1 = c[2] - c[1];
  const Vec3 e2 = c[0] - c[2];
  const double min_angle = std::min({angle_deg(e0, -e2), angle_deg(e1, -e0), angle_deg(e2, -e1)});
  const double l0 = norm(e0);
  const double l1 = norm(e1);
  const double l2 = norm(e2);
  const double twice_area = norm(numeric::area_vector(c[0], c[1], c[2]));
  const double aspect = twice_area > 0.0
                            ? std::max({l0, l1, l2}) * ((l0 + l1) + l2) / (2.0 * std::numbers::sqrt3 * twice_area)
                            : std::numeric_limits<double>::infinity();
  return {min_angle, aspect};
}

nlohmann::json number(double value) {
  if (std::isfinite(value)) return value;
  return nullptr;
}

}  // namespace

TriangleQuality triangle_quality(const TriangleSoup& mesh) {
  require_measurable(mesh, "triangle_quality");
  TriangleQuality result;
  result.faces = mesh.triangles.size();
  result.min_angle_deg = std::numeric_limits<double>::infinity();
  double min_angle_sum = 0.0;
  double aspect_sum = 0.0;
  std::uint64_t below_10 = 0;
  std::uint64_t below_20 = 0;
  for (const Triangle& t : mesh.triangles) {
    const FaceShape s = shape(canonical_corners(mesh, t));
    result.min_angle_deg = std::min(result.min_angle_deg, s.min_angle_deg);
    min_angle_sum += s.min_angle_deg;
    if (s.min_angle_deg < 10.0) ++below_10;
    if (s.min_angle_deg < 20.0) ++below_20;
    result.max_aspect_ratio = std::max(result.max_aspect_ratio, s.aspect_ratio);
    aspect_sum += s.aspect_ratio;
  }
  const auto faces = static_cast<double>(result.faces);
  result.mean_min_angle_deg = min_angle_sum / faces;
  result.share_below_10deg = static_cast<double>(below_10) / faces;
  result.share_below_20deg = static_cast<double>(below_20) / faces;
  result.mean_aspect_ratio = aspect_sum / faces;
  return result;
}

TriangleQuality triangle_quality(const TriangleSoup& mesh, const TriangleBvh& reference) {
  TriangleQuality result = triangle_quality(mesh);
  std::uint64_t inverted = 0;
  for (const Triangle& t : mesh.triangles) {
    const std::array<Vec3, 3> c = canonical_corners(mesh, t);
    if (is_inverted(reference, c[0], c[1], c[2])) ++inverted;
  }
  result.inverted_faces = inverted;
  return result;
}

nlohmann::json to_json(const TriangleQuality& quality) {
  nlohmann::json inverted = nullptr;
  if (quality.inverted_faces) inverted = *quality.inverted_faces;
  return {
      {"faces", quality.faces},
      {"min_angle_deg", number(quality.min_angle_deg)},
      {"mean_min_angle_deg", number(quality.mean_min_angle_deg)},
      {"share_below_10deg", number(quality.share_below_10deg)},
      {"share_below_20deg", number(quality.share_below_20deg)},
      {"max_aspect_ratio", number(quality.max_aspect_ratio)},
      {"mean_aspect_ratio", number(quality.mean_aspect_ratio)},
      {"inverted_faces", inverted},
  };
}

}  // namespace mesh567::metrics
