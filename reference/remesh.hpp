#pragma once
//! The whole reference pipeline (ALGORITHM.md §0): conversion, decimation, enhancement, with a report
//! per stage. This is the definition the optimized implementation must reproduce exactly.

#include "core/input/load_input.hpp"
#include "core/remesh_options.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567::reference {

//! Remeshes `input` (a soup that validate_input() accepts; std::invalid_argument otherwise) into a 5-6-7
//! mesh of the same genus. Deterministic: the same input and options give the same output soup.
RemeshResult remesh(const TriangleSoup& input, const RemeshOptions& options = {});

//! The same for an input that load_input prepared: its validation (input.validation) is not repeated.
//! Throws std::invalid_argument when that validation found a problem.
RemeshResult remesh(const LoadedInput& input, const RemeshOptions& options = {});

}  // namespace mesh567::reference
