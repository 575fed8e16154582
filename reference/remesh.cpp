#include "reference/remesh.hpp"

#include <chrono>
#include <stdexcept>

#include "core/validate.hpp"
#include "reference/decimate.hpp"
#include "reference/enhance.hpp"
#include "reference/high_valence.hpp"
#include "reference/low_valence.hpp"
#include "reference/openmesh_mesh.hpp"
#include "reference/subdivide.hpp"

namespace mesh567::reference {
namespace {

class StageTimer {
 public:
  StageTimer(RemeshResult& result, const Mesh& mesh) : result_(result), mesh_(mesh) {}

  //! Records the stage that just ended; returns true when the pipeline must stop after it.
  bool finish(Stage stage, const RemeshOptions& options) {
    const auto now = std::chrono::steady_clock::now();
    result_.stages.push_back({stage_name(stage), std::chrono::duration<double>(now - start_).count(),
                              mesh_.n_vertices() - deleted_vertices(), mesh_.n_faces() - deleted_faces()});
    start_ = now;
    if (options.on_stage) options.on_stage(result_.stages.back());
    if (options.stop_after != stage) return false;
    if (result_.stop_reason.empty()) result_.stop_reason = std::string("stopped_after_") + stage_name(stage);
    return true;
  }

 private:
  std::size_t deleted_vertices() const {
    std::size_t n = 0;
    for (const auto v : mesh_.all_vertices()) n += mesh_.status(v).deleted() ? 1u : 0u;
    return n;
  }
  std::size_t deleted_faces() const {
    std::size_t n = 0;
    for (const auto f : mesh_.all_faces()) n += mesh_.status(f).deleted() ? 1u : 0u;
    return n;
  }

  RemeshResult& result_;
  const Mesh& mesh_;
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
  Mesh mesh = to_openmesh(input);
  StageTimer timer(result, mesh);
  const auto done = [&] {
    result.mesh = to_soup(mesh);
    return result;
  };

  remove_low_valence(mesh);
  if (timer.finish(Stage::low_valence, options)) return done();

  result.subdivided = subdivide_1_to_9(mesh).ran;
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
    enhance(mesh, input, enhancement);
    timer.finish(Stage::enhance, options);
  }
  return done();
}

}  // namespace mesh567::reference
