#include "optimized/remesh.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

#include "core/validate.hpp"
#include "optimized/decimate.hpp"
#include "optimized/enhance.hpp"
#include "optimized/half_edge_mesh.hpp"
#include "optimized/high_valence.hpp"
#include "optimized/low_valence.hpp"
#include "optimized/subdivide.hpp"

namespace mesh567::optimized {
namespace {

class StageTimer {
 public:
  StageTimer(RemeshResult& result, const HalfEdgeMesh& mesh) : result_(result), mesh_(mesh) {}

  //! Records the stage that just ended; returns true when the pipeline must stop after it.
  bool finish(Stage stage, const RemeshOptions& options) {
    const auto now = std::chrono::steady_clock::now();
    result_.stages.push_back({stage_name(stage), std::chrono::duration<double>(now - start_).count(),
                              mesh_.live_vertices(), mesh_.live_faces()});
    start_ = now;
    if (options.on_stage) options.on_stage(result_.stages.back());
    if (options.stop_after != stage) return false;
    if (result_.stop_reason.empty()) result_.stop_reason = std::string("stopped_after_") + stage_name(stage);
    return true;
  }

 private:
  RemeshResult& result_;
  const HalfEdgeMesh& mesh_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

RemeshResult remesh(const TriangleSoup& input, const RemeshOptions& options) {
  const ValidationReport report = validate_input(input);
  if (!report.valid) {
    throw std::invalid_argument("remesh needs a closed, oriented, manifold triangle mesh: " +
                                (report.problems.empty() ? std::string("invalid mesh") : report.problems.front()));
  }
  RemeshResult result;
  HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(input);
  StageTimer timer(result, mesh);
  const auto done = [&] {
    result.mesh = mesh.to_soup();
    return result;
  };

  remove_low_valence(mesh);
  if (timer.finish(Stage::low_valence, options)) return done();

  SubdivideOptions subdivision;
  subdivision.threads = options.threads;
  result.subdivided = subdivide_1_to_9(mesh, subdivision).ran;
  if (timer.finish(Stage::subdivide, options)) return done();

  HighValenceOptions high;
  high.alpha = options.alpha;
  remove_high_valence(mesh, high);
  if (timer.finish(Stage::high_valence, options)) return done();

  if (options.decimate) {
    DecimateOptions decimation;
    decimation.target_faces = options.target_faces.value_or(input.triangles.size());
    decimation.flip_flatness = options.flip_flatness;
    decimation.pinned = feature_vertices(input, options.rigidity);
    decimation.surface = &input;
    decimation.slide_tolerance = options.feature_slide;
    decimation.check_invariants = options.check_invariants;
    result.stop_reason = decimate(mesh, decimation).stop_reason;
    if (timer.finish(Stage::decimate, options)) return done();
  } else {
    result.stop_reason = "decimation_disabled";
    if (options.stop_after == Stage::decimate) return done();
  }

  if (options.enhance) {
    EnhanceOptions enhancement;
    enhancement.speed = options.smooth_speed;
    enhancement.iterations = options.iterations;
    enhancement.rigidity = options.rigidity;
    enhancement.threads = options.threads;
    enhance(mesh, input, enhancement);
    timer.finish(Stage::enhance, options);
  }
  return done();
}

}  // namespace mesh567::optimized
