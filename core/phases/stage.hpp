#pragma once
//! The pipeline's phases, in the order they run (ALGORITHM.md numbers them 1 to 5), and their names on
//! the command line.

namespace mesh567 {

enum class Stage { low_valence, subdivide, high_valence, decimate, enhance };

//! The command-line name of a stage: low, subdivide, high, decimate, enhance.
const char* stage_name(Stage stage);

}  // namespace mesh567
