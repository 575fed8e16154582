#pragma once
//! The options and report of phases 1–3 run together (ALGORITHM.md §1–3, `convert_to_567` in both
//! implementations), and the hook through which the pipeline sees each phase end.

#include <functional>

#include "core/phases/high_valence.hpp"
#include "core/phases/low_valence.hpp"
#include "core/phases/stage.hpp"
#include "core/phases/subdivide.hpp"

namespace mesh567 {

struct ConvertOptions {
  SubdivideOptions subdivide;
  HighValenceOptions high_valence;
};

struct ConversionResult {
  LowValenceResult low_valence;
  SubdivideResult subdivide;
  HighValenceResult high_valence;

  friend bool operator==(const ConversionResult&, const ConversionResult&) = default;
};

//! Called after each of phases 1–3 with the phase that just ended; returning true stops the conversion
//! there (the later phases' results stay default). May be empty: then all three run.
using AfterPhase = std::function<bool(Stage)>;

//! The order of phases 1–3 and where `after_phase` stops them, written once for both implementations'
//! convert_to_567: each argument runs one phase on the caller's mesh and returns its report.
template <class LowValence, class Subdivide, class HighValence>
ConversionResult run_conversion(LowValence&& low_valence, Subdivide&& subdivide, HighValence&& high_valence,
                                const AfterPhase& after_phase) {
  ConversionResult result;
  result.low_valence = low_valence();
  if (after_phase && after_phase(Stage::low_valence)) return result;
  result.subdivide = subdivide();
  if (after_phase && after_phase(Stage::subdivide)) return result;
  result.high_valence = high_valence();
  if (after_phase) after_phase(Stage::high_valence);
  return result;
}

}  // namespace mesh567
