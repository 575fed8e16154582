#pragma once
//! Phase 5's options and report (ALGORITHM.md §5.1, §5.6), one definition for both implementations.

#include <cstddef>

#include "core/phases/progress.hpp"

namespace mesh567 {

struct EnhanceOptions {
  //! Each relaxation moves a vertex this fraction of the way to its neighbours' centroid, within the plane
  //! normal to the input surface at the vertex's correspondence.
  double speed = 0.5;
  //! The same fraction for a crease vertex's step along its crease (ALGORITHM.md 5.5.2): slower than
  //! `speed` because the faster slide, measured on CGAL's CAD meshes, gained no angle and lost Hausdorff
  //! distance.
  double slide_speed = 0.25;
  //! Number of flip-then-relax iterations; one more flip pass follows the last (ALGORITHM.md 5.5).
  int iterations = 15;
  //! A flip needs the unit normals of its two faces, and of the two faces it makes against each of them,
  //! to have dot products >= this (ALGORITHM.md 5.5.1), so no edge along a sharp crease is flipped.
  double flip_flatness = 0.5;
  //! Each iteration starts with a length pass (ALGORITHM.md 5.5.0) that collapses short edges and splits
  //! long ones, keeping every valence in 5..7, the face count within 0.99..1.04 of enhancement's start.
  bool equalise_lengths = true;
  //! Threads for the optimized implementation's first correspondences (§5.4), each iteration's proposals
  //! (§5.5), split into contiguous vertex ranges, and its acceptance pass, run level by level (ALGORITHM.md
  //! 0.4), which decides as the sequential pass does; 0 means std::thread::hardware_concurrency(). The
  //! result does not depend on it; the reference runs on one thread. (Which vertices are features is the
  //! input surface's rigidity: InputSurface.)
  unsigned threads = 0;
  //! Told the iterations finished after each iteration.
  ProgressCallback on_progress;
};

struct EnhanceResult {
  std::size_t iterations = 0;
  //! Pipeline vertices live when enhancement starts and held fixed because they are input corners: feature
  //! vertices with three or more crease edges (ALGORITHM.md 5.2).
  std::size_t fixed_vertices = 0;
  //! Pipeline vertices live when enhancement starts that are input crease vertices, free to slide along
  //! their two crease edges (the length pass may delete some, 5.5.0).
  std::size_t sliding_vertices = 0;
  //! Pipeline vertices live when enhancement starts that are input tips (feature vertices with fewer than
  //! two crease edges), moved as free vertices within a quarter of the target edge length of where they
  //! are (5.5.2; the length pass may delete some).
  std::size_t tip_vertices = 0;
  //! (vertex, iteration) pairs in which the guard refused both the relaxed-and-projected position and the
  //! projection of the vertex's current position, or a crease vertex's slide, so the vertex stayed where
  //! it was.
  std::size_t rejected_moves = 0;
  //! Edges flipped to raise the smaller minimum angle of their two faces, to bring their four vertices'
  //! valences nearer 6 (ALGORITHM.md 5.5.1 rule 6) or to replace an inverted face, over all flip passes.
  std::size_t flips = 0;
  //! The flips among them that replaced an inverted face (ALGORITHM.md 5.5.1, repair flips).
  std::size_t repair_flips = 0;
  //! The flips among them whose flatness was judged against the face that is not a cap (ALGORITHM.md
  //! 5.5.1, cap flips).
  std::size_t cap_flips = 0;
  //! Short edges collapsed and long edges split by the length passes (ALGORITHM.md 5.5.0), each with the
  //! spoke flip it may need.
  std::size_t collapses = 0;
  std::size_t splits = 0;

  friend bool operator==(const EnhanceResult&, const EnhanceResult&) = default;
};

}  // namespace mesh567
