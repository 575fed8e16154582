#pragma once
//! The pipeline's options and report, shared by the reference and optimized implementations so that
//! the command-line tool and the differential tests drive both the same way. Defaults are the paper's.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/phases/progress.hpp"
#include "core/phases/stage.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567 {

struct StageReport {
  std::string name;
  double seconds = 0.0;
  std::size_t vertices = 0;
  std::size_t faces = 0;
};

struct RemeshOptions {
  //! Decimation target; unset means the input's face count.
  std::optional<std::size_t> target_faces;
  bool decimate = true;
  bool enhance = true;
  //! Run the pipeline up to and including this stage only.
  std::optional<Stage> stop_after;
  //! High-valence removal: weight of a new vertex's own position in its relaxation.
  double alpha = 50.0;
  //! Decimation: minimum dot product of unit face normals around a flipped edge (ALGORITHM.md 4.5).
  double flip_flatness = 0.9;
  //! Enhancement: the same for its flips (ALGORITHM.md 5.5.1 rule 4). Looser than decimation's: these
  //! flips keep their vertices on the input and face along it, and most edges a 0.9 bound refuses lie
  //! on curved, not creased, parts (measured: the mean minimum angle on 17 real meshes gains 0.8 degrees).
  double enhance_flip_flatness = 0.5;
  //! Decimation: two feature vertices may merge along a crease when the merged quadric at one of them is
  //! at most this times their squared distance (ALGORITHM.md 4.3 rule 3); 0 keeps every feature vertex.
  double feature_slide = 0.3;
  //! Enhancement: an input vertex is a feature when two of its faces' normals have a dot product below this.
  double rigidity = 0.15;
  //! Enhancement: Laplacian step as a fraction of the way to the neighbours' centroid.
  double smooth_speed = 0.5;
  //! Enhancement: start each iteration with a length pass that collapses short edges and splits long ones,
  //! keeping 5-6-7 (ALGORITHM.md 5.5.0); false keeps decimation's vertices and face count.
  bool equalise_lengths = true;
  //! Enhancement: number of relax-and-project iterations.
  int iterations = 15;
  //! Threads for the steps of optimized::remesh that run in parallel (building the 1-to-9 subdivision,
  //! enhancement's proposals and first correspondences); 0 means std::thread::hardware_concurrency().
  //! The output does not depend on it. reference::remesh ignores it and runs on one thread.
  unsigned threads = 0;
  //! Test mode: check every invariant after every mutation (slow).
  bool check_invariants = false;
  //! Called after each stage, for progress reports on long runs; may be empty.
  std::function<void(const StageReport&)> on_stage;
  //! Called from within the long stages (decimation, enhancement) as they go; may be empty.
  ProgressCallback on_progress;
};

struct RemeshResult {
  TriangleSoup mesh;
  std::vector<StageReport> stages;
  //! Why the pipeline ended where it did: decimation's reason (target_reached, no_flip_possible), or
  //! decimation_disabled, or stopped_after_<stage>.
  std::string stop_reason;
  //! Whether 1-to-9 subdivision ran (it is skipped when no vertex has valence above 7).
  bool subdivided = false;
};

}  // namespace mesh567
