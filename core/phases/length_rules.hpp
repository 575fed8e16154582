#pragma once
//! Enhancement's length pass (ALGORITHM.md §5.5.0): the rules that need no mesh, written once for both
//! implementations. What stays in each is the walk over candidates, building the faces an operation makes
//! and performing it.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/canonical_triangle.hpp"
#include "core/numeric/closest_point.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/numeric/star_landing.hpp"
#include "core/numeric/surface_normals.hpp"
#include "core/numeric/surface_stars.hpp"
#include "core/phases/inversion_check.hpp"
#include "core/phases/valence_deviation.hpp"
#include "core/triangle_soup.hpp"
#include "core/vec3.hpp"

namespace mesh567 {

//! A new face's unit normal has at least this dot product with each normal it replaces: the faces of an
//! operation stay within about 26 degrees of the surface they cover.
inline constexpr double kLengthPassFlatness = 0.9;
//! A collapse keeps each old endpoint within this fraction of L of its new faces.
inline constexpr double kCollapseCoverage = 0.1;

//! The pass's edge lengths and face band for an input of area `input_area` and `faces` live faces when
//! enhancement starts.
struct LengthTargets {
  double target = 0.0;     //!< L, the edge of an equilateral triangle of area input_area / faces
  double shortest = 0.0;   //!< an edge is short below 0.8 L
  double longest = 0.0;    //!< and long above 4/3 L
  std::size_t min_faces = 0;  //!< floor(0.99 * faces): a collapse needs this + 2 live faces
  std::size_t max_faces = 0;  //!< floor(1.04 * faces): a split needs at most this - 2
};
LengthTargets length_targets(double input_area, std::size_t faces);

//! What the pass may do at a vertex (§5.5.0 "Roles"): a free vertex (not a feature, or added by a split),
//! a crease vertex or a fixed one (§5.2).
enum class LengthRole : std::uint8_t { kFree, kCrease, kFixed };

//! The collapses the pass tries for a short edge (x, y), x < y, in order: the i-th of `count` removes x
//! into y when removes_x[i], else y into x. `crease_edge` is whether (x, y) is a crease edge of the mesh.
struct CollapseAttempts {
  std::array<bool, 2> removes_x{};
  std::size_t count = 0;
};
CollapseAttempts collapse_attempts(LengthRole x, LengthRole y, bool crease_edge);

//! Whether the pass may split a long edge (x, y) whose endpoints have these roles.
bool split_allowed(LengthRole x, LengthRole y, bool crease_edge);

//! A face an operation makes (oriented corners) and the unit normals of the faces it replaces, which its
//! own normal must stay within the flatness of.
struct NewFace {
  Triangle corners{};
  std::array<Vec3, 3> replaced{};
  std::size_t replaced_count = 0;
};

//! Where `judge_new_faces` finds a vertex: its position and correspondence.
struct PlacedVertex {
  Vec3 position;
  VertexIndex correspondence = 0;
};

//! Whether every face of `faces` (canonical corners, each vertex where `at` puts it) is not degenerate,
//! upright against `normals` (the input's vertex normals, §5.4), not inverted, and flat (dot >= 0.9) to each
//! of its replaced normals; then the largest largest_cosine among them (the candidate's worst), else
//! nothing. `at(v)` returns a PlacedVertex.
template <class At>
std::optional<double> judge_new_faces(std::span<const NewFace> faces, const At& at, const std::vector<Vec3>& normals,
                                      InversionCheck& inversion) {
  double worst = 0.0;
  for (const NewFace& face : faces) {
    const Triangle t = canonical(face.corners);
    const std::array<PlacedVertex, 3> c{at(t[0]), at(t[1]), at(t[2])};
    const Vec3& p0 = c[0].position;
    const Vec3& p1 = c[1].position;
    const Vec3& p2 = c[2].position;
    if (numeric::is_degenerate(p0, p1, p2)) return std::nullopt;
    const Vec3 direction = (normals[c[0].correspondence] + normals[c[1].correspondence]) + normals[c[2].correspondence];
    if (!numeric::faces_along(p0, p1, p2, direction)) return std::nullopt;
    const Vec3 normal = numeric::unit_normal(p0, p1, p2);
    for (std::size_t i = 0; i < face.replaced_count; ++i) {
      if (!(dot(normal, face.replaced[i]) >= kLengthPassFlatness)) return std::nullopt;
    }
    if (inversion.inverted(p0, p1, p2, {c[0].correspondence, c[1].correspondence, c[2].correspondence})) {
      return std::nullopt;
    }
    worst = std::max(worst, numeric::largest_cosine(p0, p1, p2));
  }
  return worst;
}

//! The unit normal (§0.3) of face t, canonical corners, with vertex v at position(v).
template <class Position>
Vec3 face_normal(const Triangle& t, const Position& position) {
  const Triangle c = canonical(t);
  return numeric::unit_normal(position(c[0]), position(c[1]), position(c[2]));
}

//! largest_cosine (§0.3) of face t, canonical corners, with vertex v at position(v).
template <class Position>
double face_cosine(const Triangle& t, const Position& position) {
  const Triangle c = canonical(t);
  return numeric::largest_cosine(position(c[0]), position(c[1]), position(c[2]));
}

//! Whether edge (x, y), with faces (x, y, o1) and (y, x, o2), is a crease edge of the mesh: the unit
//! normals of the two faces (canonical corners, vertex v at position(v)) have a dot product below
//! `rigidity`, the input's feature threshold.
template <class Position>
bool is_crease_edge(VertexIndex x, VertexIndex y, VertexIndex o1, VertexIndex o2, const Position& position,
                    double rigidity) {
  return dot(face_normal(Triangle{x, y, o1}, position), face_normal(Triangle{y, x, o2}, position)) < rigidity;
}

//! Whether a candidate whose new faces have largest cosine `worst` keeps the shape of the faces it removes,
//! whose largest is `old_worst`: no new angle below both 15 degrees and the smallest angle removed.
bool keeps_shape(double worst, double old_worst);

//! The landing of the midpoint (pa + pb) * 0.5 on the star of ca, or on that of cb when strictly nearer.
numeric::StarLanding land_midpoint(const numeric::SurfaceStars& stars, const Vec3& pa, VertexIndex ca, const Vec3& pb,
                                   VertexIndex cb);

//! Whether p is within `limit` of at least one of `faces` (canonical corners, at position(v)).
template <class Position>
bool covered_by(const Vec3& p, std::span<const NewFace> faces, const Position& position, double limit) {
  const double limit2 = limit * limit;
  for (const NewFace& face : faces) {
    const Triangle c = canonical(face.corners);
    const Vec3 q = numeric::closest_point_on_triangle(p, position(c[0]), position(c[1]), position(c[2]));
    if (squared_norm(p - q) <= limit2) return true;
  }
  return false;
}

//! A split's flip of link edge (e, s): e (valence de before the split) loses a neighbour, t (the other of
//! the split edge's opposite vertices, dt) and z (the far vertex of (e, s), dz) gain one.
constexpr bool split_flip_valences_allowed(std::size_t de, std::size_t dt, std::size_t dz) {
  return de >= 6 && dt <= 6 && dz <= 6;
}

//! One vertex a collapse-and-spoke-flip touches: its valence before the collapse and its change.
struct ValenceChange {
  VertexIndex vertex = 0;
  long before = 0;
  long change = 0;
};

//! The deviation Σ (final − 6)² over the distinct vertices of `changes` (a vertex listed more than once
//! has its changes added), or nothing when one of them ends outside 5..7.
std::optional<long> final_valence_deviation(std::span<const ValenceChange> changes);

}  // namespace mesh567
