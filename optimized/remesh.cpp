#include "optimized/remesh.hpp"

#include <cstddef>

#include "core/remesh_pipeline.hpp"
#include "optimized/convert.hpp"
#include "optimized/decimate.hpp"
#include "optimized/enhance.hpp"
#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {
namespace {

struct OptimizedPhases {
  using Mesh = HalfEdgeMesh;

  static Mesh from_soup(const TriangleSoup& soup) { return HalfEdgeMesh::from_soup(soup); }
  static TriangleSoup to_soup(const Mesh& mesh) { return mesh.to_soup(); }
  static std::size_t live_vertices(const Mesh& mesh) { return mesh.live_vertices(); }
  static std::size_t live_faces(const Mesh& mesh) { return mesh.live_faces(); }

  static ConversionResult convert_to_567(Mesh& mesh, const ConvertOptions& options, const AfterPhase& after_phase) {
    return optimized::convert_to_567(mesh, options, after_phase);
  }
  static DecimateResult decimate(Mesh& mesh, const DecimateOptions& options) {
    return optimized::decimate(mesh, options);
  }
  static EnhanceResult enhance(Mesh& mesh, const InputSurface& input, const EnhanceOptions& options) {
    return optimized::enhance(mesh, input, options);
  }
};

}  // namespace

RemeshResult remesh(const TriangleSoup& input, const RemeshOptions& options) {
  return run_remesh_pipeline<OptimizedPhases>(input, InputSurface(input, options.rigidity), options);
}

RemeshResult remesh(const LoadedInput& input, const RemeshOptions& options) {
  return run_remesh_pipeline<OptimizedPhases>(input.soup, InputSurface(input.soup, input.validation, options.rigidity), options);
}

}  // namespace mesh567::optimized
