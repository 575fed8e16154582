#pragma once
//! The whole optimized pipeline: conversion, decimation, enhancement on the flat-array mesh, with the
//! same options, stage reports (timings aside) and output as reference::remesh.

#include "core/input/load_input.hpp"
#include "core/remesh_options.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567::optimized {

//! Remeshes `input` (a soup that validate_input() accepts; std::invalid_argument otherwise) into a 5-6-7 mesh
//! of the same genus: the reference's output soup, stop reason and per-stage counts, exactly.
RemeshResult remesh(const TriangleSoup& input, const RemeshOptions& options = {});

//! The same for an input that load_input prepared: its validation (input.validation) is not repeated.
//! Throws std::invalid_argument when that validation found a problem.
RemeshResult remesh(const LoadedInput& input, const RemeshOptions& options = {});

}  // namespace mesh567::optimized
