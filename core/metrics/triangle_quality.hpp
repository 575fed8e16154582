#pragma once
//! Shape quality of a mesh's triangles, and faces whose orientation disagrees with a reference surface.

#include <cstdint>
#include <optional>

#include <nlohmann/json_fwd.hpp>

#include "core/metrics/triangle_bvh.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567::metrics {

//! Angles in degrees. A face's angles are atan2(|cross(u, v)|, dot(u, v)) of its two edge vectors u, v at
//! each corner, so a zero-area face has a zero minimum angle. Its aspect ratio is
//! longest edge / (2 sqrt(3) inradius) = longest edge * perimeter / (4 sqrt(3) area): 1 for an equilateral
//! triangle, larger for every other shape, infinite for a zero-area face.
struct TriangleQuality {
  std::uint64_t faces = 0;
  double min_angle_deg = 0.0;       //!< smallest angle of any face
  double mean_min_angle_deg = 0.0;  //!< mean over faces of each face's smallest angle
  double share_below_10deg = 0.0;   //!< fraction of faces whose smallest angle is below 10 degrees
  double share_below_20deg = 0.0;   //!< fraction of faces whose smallest angle is below 20 degrees
  double max_aspect_ratio = 0.0;
  double mean_aspect_ratio = 0.0;
  //! Faces whose area vector has a negative dot product with that of the reference triangle nearest to
  //! the face's centroid (a zero-area face is never inverted); empty when no reference was given.
  std::optional<std::uint64_t> inverted_faces;
};

//! The shape statistics of every face of `mesh`, without inverted_faces. Sums run in face order.
//! Precondition: require_measurable (soup_preconditions.hpp); throws std::invalid_argument otherwise. O(F).
TriangleQuality triangle_quality(const TriangleSoup& mesh);

//! The same, with inverted_faces counted against the surface `reference` was built from. Same
//! precondition. O(F log F') expected time for F' reference triangles.
TriangleQuality triangle_quality(const TriangleSoup& mesh, const TriangleBvh& reference);

//! The keys faces, min_angle_deg, mean_min_angle_deg, share_below_10deg, share_below_20deg,
//! max_aspect_ratio, mean_aspect_ratio (numbers; a non-finite one, from a zero-area face, is null) and
//! inverted_faces (a number, or null without a reference).
nlohmann::json to_json(const TriangleQuality& quality);

}  // namespace mesh567::metrics
