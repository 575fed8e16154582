#pragma once
//! The stage sequence of the whole pipeline (ALGORITHM.md, phases 1 to 5), written once for both
//! implementations so that they cannot drift apart in what runs, in which order, with which options, and
//! where `stop_after` ends it. Each implementation supplies its mesh type and phase functions as `Phases`
//! (reference/remesh.cpp, optimized/remesh.cpp).

#include <chrono>
#include <stdexcept>
#include <string>

#include "core/decimate_options.hpp"
#include "core/feature_vertices.hpp"
#include "core/remesh_options.hpp"
#include "core/triangle_soup.hpp"
#include "core/validate.hpp"

namespace mesh567 {

//! What run_remesh_pipeline needs of an implementation, all static:
//!   using Mesh = ...;
//!   Mesh from_soup(const TriangleSoup&);             TriangleSoup to_soup(const Mesh&);
//!   std::size_t live_vertices(const Mesh&);          std::size_t live_faces(const Mesh&);
//!   void remove_low_valence(Mesh&);                  bool subdivide_1_to_9(Mesh&, const RemeshOptions&);
//!   void remove_high_valence(Mesh&, const RemeshOptions&);
//!   DecimateResult decimate(Mesh&, const DecimateOptions&);
//!   void enhance(Mesh&, const TriangleSoup& input, const RemeshOptions&);
//! The enhancement options both implementations' EnhanceOptions share, taken from the pipeline's.
template <class EnhanceOptions>
EnhanceOptions enhance_options(const RemeshOptions& options) {
  EnhanceOptions enhancement;
  enhancement.speed = options.smooth_speed;
  enhancement.iterations = options.iterations;
  enhancement.rigidity = options.rigidity;
  return enhancement;
}

template <class Phases>
RemeshResult run_remesh_pipeline(const TriangleSoup& input, const RemeshOptions& options) {
  const ValidationReport report = validate_input(input);
  if (!report.valid) {
    throw std::invalid_argument("remesh needs a closed, oriented, manifold triangle mesh: " +
                                (report.problems.empty() ? std::string("invalid mesh") : report.problems.front()));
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

  Phases::remove_low_valence(mesh);
  if (finish(Stage::low_valence)) return done();

  result.subdivided = Phases::subdivide_1_to_9(mesh, options);
  if (finish(Stage::subdivide)) return done();

  Phases::remove_high_valence(mesh, options);
  if (finish(Stage::high_valence)) return done();

  if (options.decimate) {
    DecimateOptions decimation;
    decimation.target_faces = options.target_faces.value_or(input.triangles.size());
    decimation.flip_flatness = options.flip_flatness;
    decimation.pinned = feature_vertices(input, options.rigidity);
    decimation.surface = &input;
    decimation.slide_tolerance = options.feature_slide;
    decimation.check_invariants = options.check_invariants;
    result.stop_reason = Phases::decimate(mesh, decimation).stop_reason;
    if (finish(Stage::decimate)) return done();
  } else {
    result.stop_reason = "decimation_disabled";
    if (options.stop_after == Stage::decimate) return done();
  }

  if (options.enhance) {
    Phases::enhance(mesh, input, options);
    finish(Stage::enhance);
  }
  return done();
}

}  // namespace mesh567
