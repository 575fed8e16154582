#include "core/phases/input_surface.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/feature_vertices.hpp"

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
      creases_(crease_vertices(soup, rigidity)), rigidity_(rigidity), triangles_(soup) {}

}  // namespace mesh567
