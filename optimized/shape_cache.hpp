#pragma once
//! Enhancement's cache of face shapes by face slot (optimized implementation only).

#include <cmath>
#include <limits>
#include <vector>

#include "core/numeric/face_geometry.hpp"
#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {

//! The shapes (largest_cosine, ALGORITHM.md 0.3, canonical corners) of enhancement's faces at the current
//! positions, by face slot, computed when first asked for and kept until a corner moves or the slot gets
//! another face: the acceptance pass asks for the star of every vertex, so for each face three times, the
//! flip pass for both faces of every edge it judges, the length pass for the faces an operation replaces.
//! A kept value is the same function of the same inputs, so the same bits. Whoever moves a vertex or
//! changes a face forgets (or sets) the values of the slots concerned. NaN marks an unknown value
//! (largest_cosine of finite corners is not NaN; if it were, it would only be computed again).
class ShapeCache {
 public:
  //! Forgets every value; `slots` is the mesh's face slot count.
  void reset(Index slots) { value_.assign(slots, std::numeric_limits<double>::quiet_NaN()); }
  //! Makes room for `slots` face slots, the new ones unknown.
  void grow(Index slots) {
    if (slots > value_.size()) value_.resize(slots, std::numeric_limits<double>::quiet_NaN());
  }
  //! The shape of the face in `slot`, whose canonical corners are at p0, p1, p2 now.
  double at(Index slot, const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    double& value = value_[slot];
    if (std::isnan(value)) value = numeric::largest_cosine(p0, p1, p2);
    return value;
  }
  void set(Index slot, double value) { value_[slot] = value; }
  void forget(Index slot) { value_[slot] = std::numeric_limits<double>::quiet_NaN(); }

 private:
  std::vector<double> value_;
};

}  // namespace mesh567::optimized
