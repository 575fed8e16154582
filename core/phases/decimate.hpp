#pragma once
//! Decimation's options and report (ALGORITHM.md §4.1, §4.7), one definition for the reference and the
//! optimized implementations, which take and return exactly the same thing.

#include <cstddef>
#include <string>
#include <vector>

#include "core/phases/input_surface.hpp"
#include "core/phases/progress.hpp"

namespace mesh567 {

//! The largest DecimateOptions::regularity_weight: an allowed collapse changes Σ(valence - 6)² by -4..2,
//! so the factor stays within 2^-64..2^32, far from underflow and overflow.
inline constexpr unsigned kMaxRegularityWeight = 16;

struct DecimateOptions {
  //! Stop once the mesh has at most this many faces; the pipeline passes its input's face count.
  //! 0 decimates as far as the rules allow.
  std::size_t target_faces = 0;
  //! A flip needs the unit normals of the faces around it to have dot products >= this with both of the
  //! flipped edge's faces (the paper's 0.9).
  double flip_flatness = 0.9;
  //! Weight of the squared edge length added to the quadric error; dimensionless because the unit-normal
  //! quadric error is a squared distance too, so the order of collapses does not depend on scale.
  double length_weight = 0.1;
  //! Vertex i is pinned when i < pinned.size() and pinned[i]: it never moves, it survives every collapse
  //! with an unpinned vertex, and an edge between two pinned vertices collapses only by a crease slide.
  //! The pipeline pins the input's feature vertices (InputSurface::features) so that geometry enhancement
  //! finds them where they were.
  std::vector<bool> pinned;
  //! Each unit by which a collapse would raise Σ(valence - 6)² over the vertices whose valence it
  //! changes multiplies its length term by 2^regularity_weight (and each unit it lowers it divides it):
  //! collapses that leave valence 6 behind go first, so the mesh decimation leaves is regular enough
  //! for relaxation to shape its triangles well. 0 ranks by quadric error and length alone. At most
  //! kMaxRegularityWeight.
  unsigned regularity_weight = 1;
  //! Two pinned vertices may merge when the merged quadric at one of them is at most this times the
  //! squared edge length (a slide along a crease; the survivor stays put). 0 keeps every pinned vertex.
  double slide_tolerance = 0.0;
  //! The surface every collapse's placement is projected onto, so that vertices stay on it (the pipeline
  //! passes its input's analysis); nullptr means the mesh itself as decimation starts. Must outlive the call.
  const InputSurface* surface = nullptr;
  //! Test mode: after every collapse and flip, check the mesh (validate), every valence in 5..7 and
  //! every cached edge cost and admissibility against a fresh evaluation; throw std::logic_error on a
  //! violation. O(E) per operation.
  bool check_invariants = false;
  //! Threads for the optimized implementation's start (every vertex's quadric and correspondence, in
  //! contiguous vertex ranges); 0 means std::thread::hardware_concurrency(). The collapses are sequential,
  //! so the result does not depend on it; the reference runs on one thread.
  unsigned threads = 0;
  //! Told the faces removed so far every kProgressInterval collapses and flips, and at the end.
  ProgressCallback on_progress;
};

//! Why decimation stopped.
inline constexpr const char* kTargetReached = "target_reached";
inline constexpr const char* kNoFlipPossible = "no_flip_possible";

struct DecimateResult {
  std::size_t collapses = 0;
  std::size_t flips = 0;
  std::size_t flip_passes = 0;
  std::size_t faces_before = 0;
  std::size_t faces_after = 0;
  //! kTargetReached: faces_after <= target_faces. kNoFlipPossible: no collapse is allowed and the last
  //! flip pass flipped nothing.
  std::string stop_reason;
};

//! What decimation reports through on_progress: faces removed so far, of those the target asks to remove.
inline ProgressUpdate decimation_progress(std::size_t faces_before, std::size_t faces_now, std::size_t target) {
  const std::size_t done = faces_before - faces_now;
  const std::size_t wanted = faces_before > target ? faces_before - target : 0;
  return {Stage::decimate, done, wanted > done ? wanted : done, faces_now};
}

}  // namespace mesh567
