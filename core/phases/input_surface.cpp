#include "core/phases/input_surface.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/canonical_triangle.hpp"
#include "core/feature_vertices.hpp"
#include "core/numeric/face_geometry.hpp"

namespace mesh567 {
namespace {

//! Runs before the members are built: SurfaceStars' precondition (a triangle, finite positions) is
//! part of what validation checks.
const TriangleSoup& validated(const TriangleSoup& soup, const ValidationReport& report, double rigidity) {
  if (!std::isfinite(rigidity)) throw std::invalid_argument("the feature rigidity must be finite");
  if (!report.valid) {
    throw std::invalid_argument("the input is not a closed, oriented, manifold triangle mesh: " +
                                (report.problems.empty() ? std::string("invalid mesh") : report.problems.front()));
  }
  return soup;
}

}  // namespace

InputSurface::InputSurface(const TriangleSoup& soup, double rigidity)
    : InputSurface(soup, validate_input(soup), rigidity) {}

InputSurface::InputSurface(const TriangleSoup& soup, const ValidationReport& validation, double rigidity)
    : stars_(validated(soup, validation, rigidity)), features_(feature_vertices(soup, rigidity)),
      creases_(crease_vertices(soup, rigidity)), rigidity_(rigidity), triangles_(soup) {
  corners_.reserve(soup.triangles.size());
  for (const Triangle& face : soup.triangles) {
    const Triangle t = canonical(face);
    const std::vector<Vec3>& p = soup.positions;
    area_ += 0.5 * norm(numeric::area_vector(p[t[0]], p[t[1]], p[t[2]]));
    corners_.push_back(t);
  }
}

VertexIndex InputSurface::nearest_corner(const Vec3& q) const {
  const metrics::NearestTriangle nearest = triangles_.nearest(q);
  const Triangle& t = corners_[nearest.triangle];
  const std::vector<Vec3>& p = positions();
  VertexIndex corner = t[0];
  double best = squared_norm(p[t[0]] - nearest.point);
  for (std::size_t k = 1; k < 3; ++k) {
    const double d = squared_norm(p[t[k]] - nearest.point);
    if (d < best || (d == best && t[k] < corner)) {
      best = d;
      corner = t[k];
    }
  }
  return corner;
}

}  // namespace mesh567
