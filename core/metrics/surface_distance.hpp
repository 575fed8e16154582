#pragma once
//! Hausdorff, mean and RMS distance between two triangle surfaces, by dense deterministic sampling of each
//! against exact point-to-triangle distances to the other.

#include <cstdint>

#include <nlohmann/json_fwd.hpp>

#include "core/metrics/surface_sampling.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567::metrics {

struct SurfaceDistanceOptions {
  //! How each surface is sampled (the same options for both).
  SamplingOptions sampling;
  //! Worker threads for the distance queries; 0 means std::thread::hardware_concurrency(). The result is
  //! the same bits for every value.
  unsigned threads = 0;
};

//! Distances in the meshes' length unit. "Forward" measures A's samples against B's surface, "backward"
//! B's against A's. Maxima are over all samples (face, edge, vertex); means and RMS are area-weighted
//! integrals over the face samples only (sample_surface's weights), and "area" below is the sum of those
//! weights (the surface area up to rounding).
struct SurfaceDistance {
  double forward = 0.0;    //!< max over A's samples of the distance to B
  double backward = 0.0;   //!< max over B's samples of the distance to A
  double symmetric = 0.0;  //!< max(forward, backward): the (sampled) Hausdorff distance
  double relative = 0.0;   //!< symmetric / diagonal (0 when both are 0, infinite when only the diagonal is)
  double diagonal = 0.0;   //!< the diagonal of the bounding box of A's referenced vertices
  //! Over the union of both directions, area-weighted: (integral over A of d_B + integral over B of d_A)
  //! / (area A + area B); 0 when both areas are 0.
  double mean = 0.0;
  //! The same union: sqrt((integral over A of d_B^2 + integral over B of d_A^2) / (area A + area B)).
  double rms = 0.0;
  double forward_mean = 0.0;   //!< integral over A of d_B / area A (0 when area A is 0)
  double forward_rms = 0.0;    //!< sqrt(integral over A of d_B^2 / area A)
  double backward_mean = 0.0;  //!< integral over B of d_A / area B
  double backward_rms = 0.0;   //!< sqrt(integral over B of d_A^2 / area B)
  Vec3 forward_at;             //!< the first of A's samples (in sample_surface's order) at distance forward
  Vec3 backward_at;            //!< the first of B's samples at distance backward
  std::uint64_t forward_samples = 0;   //!< how many samples of A were measured
  std::uint64_t backward_samples = 0;  //!< how many samples of B were measured
};

//! Samples A and B with sample_surface and measures every sample's exact distance to the other surface
//! through a TriangleBvh. Sums and maxima are taken sequentially in sample order, so the result does not
//! depend on options.threads. Precondition: require_measurable (soup_preconditions.hpp) for both; throws
//! std::invalid_argument otherwise. O(F log F + S log F) expected time for S samples, O(F + S) memory.
SurfaceDistance surface_distance(const TriangleSoup& a, const TriangleSoup& b,
                                 const SurfaceDistanceOptions& options = {});

//! The keys forward, backward, symmetric, relative, rms, mean, diagonal, forward_mean, forward_rms,
//! backward_mean, backward_rms, forward_samples, backward_samples (numbers), forward_at, backward_at
//! ([x, y, z]). A non-finite number (relative with a zero diagonal) is written as null.
nlohmann::json to_json(const SurfaceDistance& distance);

}  // namespace mesh567::metrics
