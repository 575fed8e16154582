#pragma once
//! Dense, deterministic, stratified point samples of a triangle surface, for distance integrals and maxima.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::metrics {

struct SamplingOptions {
  //! About how many face samples to spread over the whole surface, in proportion to area.
  std::uint64_t face_sample_budget = 1'000'000;
  //! Every triangle gets at least this many face samples (rounded up to a square number, see below).
  std::uint32_t min_samples_per_triangle = 1;
  //! Every edge gets at least this many points strictly between its ends.
  std::uint32_t min_samples_per_edge = 1;
};

//! The samples, in this order: face samples (triangle by triangle), edge samples (edges ordered by their
//! (smaller, larger) vertex index pair), then every referenced vertex once (ascending index).
struct SurfaceSamples {
  std::vector<Vec3> points;
  //! The area each point stands for: area / r^2 for a face sample of a triangle of resolution r, zero for
  //! edge and vertex samples (they sharpen maxima only).
  std::vector<double> weights;
  std::size_t face_samples = 0;
  std::size_t edge_samples = 0;
  std::size_t vertex_samples = 0;
  double area = 0.0;  //!< the surface area: the sum of the triangle areas (of the weights, up to rounding)
};

//! Samples the surface. Triangle f of area A_f (corners in canonical order) gets resolution
//! r_f = max(ceil(sqrt(min_samples_per_triangle)), round(sqrt(face_sample_budget * A_f / total area)))
//! (r_f = the minimum when the total area is zero), capped at 2^16. It is split into r_f^2 congruent
//! sub-triangles by the lines parallel to its sides through the points i / r_f of its edges, and each
//! sub-triangle's centroid is a face sample (barycentric coordinates that are multiples of 1 / (3 r_f)).
//! So the face samples number about max(budget, F * minimum) and integrate with the midpoint rule on
//! equal areas. Edge {u, v} gets s = max(min_samples_per_edge, r - 1) points u + (k / (s + 1)) (v - u),
//! k = 1..s, where r is the largest resolution of the triangles using the edge: the grid points of its
//! finest triangle. Precondition: require_measurable (soup_preconditions.hpp); throws
//! std::invalid_argument otherwise. O(F log F + samples) time, O(samples) memory (32 bytes each).
SurfaceSamples sample_surface(const TriangleSoup& soup, const SamplingOptions& options = {});

}  // namespace mesh567::metrics
