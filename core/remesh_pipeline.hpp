#pragma once
//! The stage sequence of the whole pipeline (ALGORITHM.md, phases 1 to 5), written once for both
//! implementations so that they cannot drift apart in what runs, in which order, with which options, and
//! where `stop_after` ends it. Each implementation names its mesh type and phase functions as `Phases`
//! (reference/remesh.cpp, optimized/remesh.cpp).

#include <chrono>
#include <stdexcept>
#include <string>

#include "core/phases/convert.hpp"
#include "core/phases/decimate.hpp"
#include "core/phases/enhance.hpp"
#include "core/phases/input_surface.hpp"
#include "core/remesh_options.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567 {

//! What run_remesh_pipeline needs of an implementation, all static:
//!   using Mesh = ...;
//!   Mesh from_soup(const TriangleSoup&);             TriangleSoup to_soup(const Mesh&);
//!   std::size_t live_vertices(const Mesh&);          std::size_t live_faces(const Mesh&);
//!   ConversionResult convert_to_567(Mesh&, const ConvertOptions&, const AfterPhase&);
//!   DecimateResult decimate(Mesh&, const DecimateOptions&);
//!   EnhanceResult enhance(Mesh&, const InputSurface&, const EnhanceOptions&);
//! `surface` is the input's analysis (validation, feature vertices, surface stars), built once by the
//! caller and handed to decimation and enhancement; it must be built from `input` at options.rigidity
//! (std::invalid_argument otherwise).
template <class Phases>
RemeshResult run_remesh_pipeline(const TriangleSoup& input, const InputSurface& surface, const RemeshOptions& options) {
  if (surface.rigidity() != options.rigidity || surface.positions().size() != input.positions.size()) {
    throw std::invalid_argument("remesh: the input's analysis was built for another input or rigidity");
  }
  RemeshResult result;
  typename Phases::Mesh mesh = Phases::from_soup(input);
  auto stage_start = std::chrono::steady_clock::now();
  // Records the stage that just ended; true when the pipeline stops after it.
  const auto finish = [&](Stage stage) {
    const auto now = std::chrono::steady_clock::now();
    result.stages.push_back({stage_name(stage), std::chrono::duration<double>(now - stage_start).count(),
                             Phases::live_vertices(mesh), Phases::live_faces(mesh)});
    stage_start = now;
    if (options.on_stage) options.on_stage(result.stages.back());
    if (options.stop_after != stage) return false;
    if (result.stop_reason.empty()) result.stop_reason = std::string("stopped_after_") + stage_name(stage);
    return true;
  };
  const auto done = [&] {
    result.mesh = Phases::to_soup(mesh);
    return result;
  };

  ConvertOptions conversion;
  conversion.subdivide.threads = options.threads;
  conversion.high_valence.alpha = options.alpha;
  conversion.high_valence.rigidity = options.rigidity;
  result.subdivided = Phases::convert_to_567(mesh, conversion, finish).subdivide.ran;
  if (!result.stop_reason.empty()) return done();

  if (options.decimate) {
    DecimateOptions decimation;
    decimation.target_faces = options.target_faces.value_or(input.triangles.size());
    decimation.flip_flatness = options.flip_flatness;
    decimation.pinned = surface.features();
    decimation.surface = &surface;
    decimation.slide_tolerance = options.feature_slide;
    decimation.check_invariants = options.check_invariants;
    decimation.on_progress = options.on_progress;
    decimation.threads = options.threads;
    result.stop_reason = Phases::decimate(mesh, decimation).stop_reason;
    if (finish(Stage::decimate)) return done();
  } else {
    result.stop_reason = "decimation_disabled";
    if (options.stop_after == Stage::decimate) return done();
  }

  if (options.enhance) {
    EnhanceOptions enhancement;
    enhancement.speed = options.smooth_speed;
    enhancement.flip_flatness = options.enhance_flip_flatness;
    enhancement.iterations = options.iterations;
    enhancement.equalise_lengths = options.equalise_lengths;
    enhancement.threads = options.threads;
    enhancement.on_progress = options.on_progress;
    Phases::enhance(mesh, surface, enhancement);
    finish(Stage::enhance);
  }
  return done();
}

}  // namespace mesh567
