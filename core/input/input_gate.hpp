#pragma once
//! The input gate's one geometric rule, shared by validate_input() and repair: a face is too thin for the
//! pipelines when its smallest height (twice its area over its longest side) is at most 1e-10 of the
//! mesh's coordinate range. Rounding error in a position is about 1e-16 of the largest coordinate, so the
//! pieces of such a face would be exactly flat after 1-to-9 subdivision or refinement.

#include "core/triangle_soup.hpp"
#include "core/vec3.hpp"

namespace mesh567 {

class InputGate {
 public:
  //! The threshold of `soup`: 1e-10 of the larger of the bounding-box diagonal of all its positions and
  //! their largest absolute coordinate (so that a mesh far from the origin is judged by its rounding).
  explicit InputGate(const TriangleSoup& soup);

  //! The smallest height a face may have, in the mesh's units.
  double thinnest() const { return thinnest_; }

  //! Whether the face (a, b, c) is below the gate: zero cross product, or smallest height <= thinnest().
  //! Compared squared, without a square root, so that the answer is exact for the computed cross product.
  bool rejects(const Vec3& a, const Vec3& b, const Vec3& c) const;

 private:
  double thinnest_ = 0.0;
};

}  // namespace mesh567
