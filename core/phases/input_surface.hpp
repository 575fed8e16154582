#pragma once
//! The input surface as decimation and enhancement use it (ALGORITHM.md §4.2, §5.2–5.3), analysed once
//! per run and handed to both phases: its validation, its surface stars (with the nearest-vertex grid),
//! its feature vertices and which of them are crease vertices, and the hierarchy over its triangles that
//! finds the input face nearest to a point (enhancement's inverted-face guard, §5.4).

#include <optional>
#include <vector>

#include "core/crease_vertices.hpp"
#include "core/metrics/triangle_bvh.hpp"
#include "core/numeric/surface_stars.hpp"
#include "core/triangle_soup.hpp"
#include "core/validate.hpp"

namespace mesh567 {

class InputSurface {
 public:
  //! Analyses `soup` (it need not outlive this object). Throws std::invalid_argument naming the first
  //! problem unless validate_input() accepts it (core/validate.hpp: what the pipeline accepts), or when
  //! `rigidity` is not finite. O(V log V + F log F + Σ valence²).
  InputSurface(const TriangleSoup& soup, double rigidity);
  //! The same for a soup whose validate_input() report the caller has already (load_input does): no
  //! second validation. `validation` must be that report; throws std::invalid_argument unless it is valid.
  InputSurface(const TriangleSoup& soup, const ValidationReport& validation, double rigidity);

  const numeric::SurfaceStars& stars() const { return stars_; }
  const std::vector<Vec3>& positions() const { return stars_.positions(); }
  //! feature_vertices(soup, rigidity) (core/feature_vertices.hpp): one flag per input vertex.
  const std::vector<bool>& features() const { return features_; }
  //! crease_vertices(soup, rigidity) (core/crease_vertices.hpp): one entry per input vertex, the ends of
  //! its slide domain when it is a crease vertex.
  const std::vector<std::optional<CreaseEnds>>& creases() const { return creases_.creases; }
  //! crease_analysis(soup, rigidity, features()).tips: the feature vertices on no crease line through them.
  const std::vector<bool>& tips() const { return creases_.tips; }
  double rigidity() const { return rigidity_; }
  //! The sum, in the soup's face order, of half the norm of each triangle's area vector (canonical
  //! corners): the target of enhancement's length pass (ALGORITHM.md 5.5.0) is set from it.
  double area() const { return area_; }
  //! The input's triangles, in the soup's order, for exact nearest-triangle queries: the same hierarchy
  //! the quality metric builds over the input (core/metrics/triangle_quality.hpp), so a face that
  //! metrics::is_inverted finds inverted against it is the face the metric counts.
  const metrics::TriangleBvh& triangles() const { return triangles_; }
  //! Of the canonical corners of the input triangle nearest to q (triangles().nearest(q)), the one nearest
  //! to that triangle's closest point, the smaller index on a tie: a vertex whose star holds the nearest
  //! triangle (ALGORITHM.md 5.4). Precondition: q is finite.
  VertexIndex nearest_corner(const Vec3& q) const;

 private:
  numeric::SurfaceStars stars_;
  std::vector<bool> features_;
  CreaseAnalysis creases_;
  double rigidity_;
  double area_ = 0.0;
  metrics::TriangleBvh triangles_;
  std::vector<Triangle> corners_;  // the soup's triangles, canonical, in the soup's order
};

}  // namespace mesh567
