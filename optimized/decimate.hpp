#pragma once
//! Phase 4 (ALGORITHM-decimation-enhancement.md §4) on the flat-array mesh: greedy 5-6-7-preserving QEM
//! edge collapse with flip passes when no collapse is left. Same collapses, flips, positions and stop
//! reason as reference::decimate.

#include <cstddef>
#include <string>
#include <vector>

#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {

struct DecimateOptions {
  //! Stop once the mesh has at most this many faces; 0 decimates as far as the rules allow.
  std::size_t target_faces = 0;
  //! Minimum dot product of unit face normals around a flipped edge (the paper's 0.9).
  double flip_flatness = 0.9;
  //! Weight of the squared edge length added to the quadric error.
  double length_weight = 0.1;
  //! Vertex i is pinned when i < pinned.size() and pinned[i]: never moved; deleted only by a crease slide.
  std::vector<bool> pinned;
  //! §4.3 rule 3: two pinned vertices may merge when the merged quadric at one of them is at most this
  //! times the squared edge length. 0 keeps every pinned vertex.
  double slide_tolerance = 0.0;
  //! The surface every placement is projected onto (§4.3); nullptr means the mesh as decimation starts.
  //! Must outlive the call.
  const TriangleSoup* surface = nullptr;
  //! Test mode: after every collapse and flip, validate the mesh, check every valence in 5..7 and every
  //! cached admissibility and cost against a fresh evaluation; std::logic_error on a violation. O(E) each.
  bool check_invariants = false;
};

inline constexpr const char* kTargetReached = "target_reached";
inline constexpr const char* kNoFlipPossible = "no_flip_possible";

struct DecimateResult {
  std::size_t collapses = 0;
  std::size_t flips = 0;
  std::size_t flip_passes = 0;
  std::size_t faces_before = 0;
  std::size_t faces_after = 0;
  std::string stop_reason;  //!< kTargetReached or kNoFlipPossible
};

//! Decimates a closed 5-6-7 mesh in place (§4.4): collapses the allowed edge of smallest key
//! (cost, a, b) until the target is reached, running a flip pass (§4.5) whenever no collapse is allowed.
//! Deleted vertices stay tombstones (no compaction), so indices keep their meaning for enhancement.
//! Throws std::invalid_argument when a live vertex has valence outside 5..7, flip_flatness is not finite
//! or length_weight is negative or not finite. O(E) to start; per collapse
//! O(1) re-evaluations and O(log E) queue updates; per flip pass O(E).
DecimateResult decimate(HalfEdgeMesh& mesh, const DecimateOptions& options = {});

}  // namespace mesh567::optimized
