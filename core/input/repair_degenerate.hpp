#pragma once
//! Repair of exact degeneracies (ALGORITHM.md, appendix R): removes every face that the input gate
//! (core/input/input_gate.hpp) rejects from a closed, oriented 2-manifold by edge collapses and edge flips
//! that keep it a closed, oriented 2-manifold of the same genus. Vertices never move off the input's
//! positions: a collapse puts the two endpoints of an edge at one of their positions.

#include <cstddef>
#include <string>

#include "core/triangle_soup.hpp"

namespace mesh567 {

struct RepairReport {
  std::size_t collapses = 0;
  std::size_t flips = 0;
  std::size_t faces_before = 0;
  std::size_t faces_after = 0;
  //! An upper bound on how far any point of the surface moved (the Hausdorff distance between the input
  //! and the repaired surface, in the mesh's units): per face, the sum of what the operations that made
  //! it contributed (a collapse its edge's length, a flip twice the removed cap's height); 0 when only
  //! exactly flat caps were flipped.
  double max_distance = 0.0;
};

//! Repairs `soup` in place, deterministically (one thread, faces in index order). A mesh with no face
//! below the gate is left exactly as it is. Otherwise the repaired soup keeps the face order of the
//! input's face slots (a flip rewrites its two faces in place, a collapse removes two) and drops the
//! vertices collapses removed, keeping the others' order (drop_unreferenced_vertices).
//! Preconditions: validate(soup) reports no problem but zero_area and too_thin (std::invalid_argument
//! otherwise, the soup unchanged). Throws InputError naming `name` and the face ("face N (a, b, c)": its
//! slot in the input's face list and its corners then) when a degenerate face can be removed only by
//! changing the topology (a collapse that breaks the link condition, a flip that is blocked or makes
//! nothing thicker), or when the repair does not converge; the soup is then unspecified.
//! O((F + K) log F) for K operations, O(V + F) memory.
RepairReport repair_degenerate_faces(TriangleSoup& soup, const std::string& name);

}  // namespace mesh567
