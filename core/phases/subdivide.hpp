#pragma once
//! Phase 2's options and report (ALGORITHM.md §2), one definition for both implementations.

#include <cstddef>

namespace mesh567 {

struct SubdivideOptions {
  //! Subdivide even when no vertex has valence above 7 (by default the phase is then skipped, since
  //! the only purpose of the subdivision is to prepare high-valence removal).
  bool force = false;
  //! Threads for the optimized implementation's construction of the refined arrays (contiguous vertex,
  //! edge and face ranges); 0 means std::thread::hardware_concurrency(). The mesh built does not depend
  //! on it, down to the arrays; the reference runs on one thread.
  unsigned threads = 0;
};

struct SubdivideResult {
  bool ran = false;
  std::size_t vertices_added = 0;  //!< 2E + F when it ran
  std::size_t faces_after = 0;

  friend bool operator==(const SubdivideResult&, const SubdivideResult&) = default;
};

}  // namespace mesh567
