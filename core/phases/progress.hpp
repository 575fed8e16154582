#pragma once
//! How a long phase tells its caller how far it has come. Reporting never changes a result: a phase calls
//! the callback between operations, from the thread that runs it, and ignores what it does.

#include <cstddef>
#include <functional>

#include "core/phases/stage.hpp"

namespace mesh567 {

struct ProgressUpdate {
  Stage stage = Stage::low_valence;
  //! Decimation: faces removed so far; enhancement: iterations finished.
  std::size_t done = 0;
  //! Decimation: faces to remove (faces before minus the target, at least `done`); enhancement: iterations.
  std::size_t total = 0;
  //! Live faces now.
  std::size_t faces = 0;
};

//! May be empty. Called every kProgressInterval operations of a phase and once when it ends.
using ProgressCallback = std::function<void(const ProgressUpdate&)>;

//! Operations (collapses and flips in decimation) between two calls: frequent enough for a display
//! updated several times a second on million-face meshes, rare enough to cost nothing.
inline constexpr std::size_t kProgressInterval = 4096;

}  // namespace mesh567
