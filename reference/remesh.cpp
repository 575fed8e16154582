#include "reference/remesh.hpp"

#include <cstddef>

#include "core/remesh_pipeline.hpp"
#include "reference/decimate.hpp"
#include "reference/enhance.hpp"
#include "reference/high_valence.hpp"
#include "reference/low_valence.hpp"
#include "reference/openmesh_mesh.hpp"
#include "reference/subdivide.hpp"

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

  static void remove_low_valence(Mesh& mesh) { reference::remove_low_valence(mesh); }
  static bool subdivide_1_to_9(Mesh& mesh, const RemeshOptions& /*one thread*/) {
    return reference::subdivide_1_to_9(mesh).ran;
  }
  static void remove_high_valence(Mesh& mesh, const RemeshOptions& options) {
    HighValenceOptions high;
    high.alpha = options.alpha;
    reference::remove_high_valence(mesh, high);
  }
  static DecimateResult decimate(Mesh& mesh, const DecimateOptions& options) {
    return reference::decimate(mesh, options);
  }
  static void enhance(Mesh& mesh, const TriangleSoup& input, const RemeshOptions& options) {
    reference::enhance(mesh, input, enhance_options<EnhanceOptions>(options));
  }
};

}  // namespace

RemeshResult remesh(const TriangleSoup& input, const RemeshOptions& options) {
  return run_remesh_pipeline<ReferencePhases>(input, options);
}

}  // namespace mesh567::reference
