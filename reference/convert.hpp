#pragma once
//! Phases 1–3 of the pipeline in order (ALGORITHM.md §1–3): any closed mesh to a 5-6-7 mesh with the
//! same topology, before decimation and enhancement. The pipeline runs them through this function too.

#include "core/phases/convert.hpp"
#include "reference/high_valence.hpp"
#include "reference/low_valence.hpp"
#include "reference/openmesh_mesh.hpp"
#include "reference/subdivide.hpp"

namespace mesh567::reference {

using mesh567::ConversionResult;
using mesh567::ConvertOptions;

//! remove_low_valence, subdivide_1_to_9, remove_high_valence on `mesh`, calling `after_phase` after each
//! and stopping where it returns true. After all three every vertex has valence 5, 6 or 7 and the Euler
//! characteristic is unchanged. Same preconditions and exceptions as the phases.
ConversionResult convert_to_567(Mesh& mesh, const ConvertOptions& options = {}, const AfterPhase& after_phase = {});

}  // namespace mesh567::reference
