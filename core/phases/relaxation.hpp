#pragma once
//! Enhancement's proposal for one vertex (ALGORITHM.md §5.5, steps 1–3, and a crease vertex's slide),
//! written once for both implementations: it needs no mesh, only the vertex's neighbours and the
//! positions at the start of the iteration.

#include <vector>

#include "core/crease_vertices.hpp"
#include "core/numeric/star_landing.hpp"
#include "core/numeric/surface_stars.hpp"
#include "core/triangle_soup.hpp"
#include "core/vec3.hpp"

namespace mesh567 {

//! The centroid of `ring` (v's neighbours; sorted ascending here, so the sum's order is the indices'),
//! the tangential step from start[v] toward it along the plane normal to `normal` at `speed`, landed on
//! the star of input vertex `correspondence`.
numeric::StarLanding relaxation_proposal(std::vector<VertexIndex>& ring, const std::vector<Vec3>& start, VertexIndex v,
                                         VertexIndex correspondence, const Vec3& normal,
                                         const numeric::SurfaceStars& stars, double speed);

//! A crease vertex's proposal: the point of its slide domain, the input segments from `input_vertex` to
//! each of `ends`, nearest to start[v] + speed * (centroid of `ring` - start[v]); the segment to ends[0]
//! on a tie. `ring` is sorted as above; `input_vertex` is v's input vertex (its correspondence).
Vec3 slide_proposal(std::vector<VertexIndex>& ring, const std::vector<Vec3>& start, VertexIndex v,
                    VertexIndex input_vertex, const CreaseEnds& ends, const numeric::SurfaceStars& stars, double speed);

}  // namespace mesh567
