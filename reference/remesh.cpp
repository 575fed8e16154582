#include "reference/remesh.hpp"

#include <cstddef>

#include "core/remesh_pipeline.hpp"
#include "reference/convert.hpp"
#include "reference/decimate.hpp"
#include "reference/enhance.hpp"
#include "reference/openmesh_mesh.hpp"

namespace mesh567::reference {
namespace {

struct ReferencePhases {
  using Mesh = reference::Mesh;

  static Mesh from_soup(const TriangleSoup& soup) { return to_openmesh(soup); }
  static TriangleSoup to_soup(const Mesh& mesh) { return reference::to_soup(mesh); }

  static std::size_t live_vertices(const Mesh& mesh) {
    std::size_t deleted = 0;
    for (const auto v : mesh.all_vertices()) deleted += mesh.status(v).deleted() ? 1U : 0U;
    return mesh.n_vertices() - deleted;
  }
  static std::size_t live_faces(const Mesh& mesh) {
    std::size_t deleted = 0;
    for (const auto f : mesh.all_faces()) deleted += mesh.status(f).deleted() ? 1U : 0U;
    return mesh.n_faces() - deleted;
  }

  static ConversionResult convert_to_567(Mesh& mesh, const ConvertOptions& options, const AfterPhase& after_phase) {
    return reference::convert_to_567(mesh, options, after_phase);
  }
  static DecimateResult decimate(Mesh& mesh, const DecimateOptions& options) {
    return reference::decimate(mesh, options);
  }
  static EnhanceResult enhance(Mesh& mesh, const InputSurface& input, const EnhanceOptions& options) {
    return reference::enhance(mesh, input, options);
  }
};

}  // namespace

RemeshResult remesh(const TriangleSoup& input, const RemeshOptions& options) {
  return run_remesh_pipeline<ReferencePhases>(input, InputSurface(input, options.rigidity), options);
}

RemeshResult remesh(const LoadedInput& input, const RemeshOptions& options) {
  return run_remesh_pipeline<ReferencePhases>(input.soup, InputSurface(input.soup, input.validation, options.rigidity), options);
}

}  // namespace mesh567::reference
