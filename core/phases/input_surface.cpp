#include "core/phases/input_surface.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/canonical_triangle.hpp"
#include "core/feature_vertices.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/star_landing.hpp"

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
      creases_(crease_analysis(soup, rigidity, features_)), rigidity_(rigidity), triangles_(soup) {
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
  return numeric::nearest_corner_of(corners_[nearest.triangle], nearest.point, positions());
}

}  // namespace mesh567
