#pragma once
//! Enhancement's decision for one vertex in the acceptance pass (ALGORITHM.md §5.5.2), written once for
//! both implementations: the order of the candidates lives here, the tests on the mesh in the callers.
//! A crease vertex has one candidate only (accept_slide): the projection of where it is onto the star of
//! its input vertex would keep it on the input surface but could take it off its crease.

#include "core/numeric/star_landing.hpp"
#include "core/numeric/surface_stars.hpp"
#include "core/vec3.hpp"

namespace mesh567 {

//! A tip's reach (§5.5.2): whether a candidate position x of the tip whose input position is
//! `input_position` is within a quarter of the length pass's target edge `target_length` (§5.5.0) of it.
inline bool within_tip_reach(const Vec3& x, const Vec3& input_position, double target_length) {
  const double reach = 0.25 * target_length;
  return squared_norm(x - input_position) <= reach * reach;
}

//! Moves a vertex at `position` with `correspondence` to `proposal` when `is_safe(point, corner)` and
//! `keeps_angles(point)` hold for it; otherwise to the landing of `position` on the star of
//! `correspondence` when that is safe (no angle test: for a vertex on the surface this is no move).
//! Returns false, leaving both unchanged, when neither candidate is safe (a rejected move). The callables
//! see `position` and `correspondence` unchanged.
template <class IsSafe, class KeepsAngles>
bool accept_move(const numeric::SurfaceStars& stars, const Vec3& proposed_point, VertexIndex proposed_corner,
                 Vec3& position, VertexIndex& correspondence, IsSafe is_safe, KeepsAngles keeps_angles) {
  // The angle test first: it is the cheaper one (is_safe searches the input's nearest triangles).
  if (keeps_angles(proposed_point) && is_safe(proposed_point, proposed_corner)) {
    position = proposed_point;
    correspondence = proposed_corner;
    return true;
  }
  const numeric::StarLanding projection = numeric::land_on_star(stars, position, correspondence);
  if (!is_safe(projection.point, projection.corner)) return false;
  position = projection.point;
  correspondence = projection.corner;
  return true;
}

//! Moves a crease vertex at `position`, whose correspondence is its input vertex `input_vertex`, to
//! `proposed_point` when `is_safe(proposed_point, input_vertex)` and `keeps_angles(proposed_point)` hold;
//! otherwise returns false and leaves `position` (a rejected move).
template <class IsSafe, class KeepsAngles>
bool accept_slide(const Vec3& proposed_point, VertexIndex input_vertex, Vec3& position, IsSafe is_safe,
                  KeepsAngles keeps_angles) {
  if (!keeps_angles(proposed_point) || !is_safe(proposed_point, input_vertex)) return false;
  position = proposed_point;
  return true;
}

}  // namespace mesh567
