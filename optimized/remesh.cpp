#include "optimized/remesh.hpp"

#include <cstddef>

#include "core/remesh_pipeline.hpp"
#include "optimized/decimate.hpp"
#include "optimized/enhance.hpp"
#include "optimized/half_edge_mesh.hpp"
#include "optimized/high_valence.hpp"
#include "optimized/low_valence.hpp"
#include "optimized/subdivide.hpp"

namespace mesh567::optimized {
namespace {

struct OptimizedPhases {
  using Mesh = HalfEdgeMesh;

  static Mesh from_soup(const TriangleSoup& soup) { return HalfEdgeMesh::from_soup(soup); }
  static TriangleSoup to_soup(const Mesh& mesh) { return mesh.to_soup(); }
  static std::size_t live_vertices(const Mesh& mesh) { return mesh.live_vertices(); }
  static std::size_t live_faces(const Mesh& mesh) { return mesh.live_faces(); }

  static void remove_low_valence(Mesh& mesh) { optimized::remove_low_valence(mesh); }
  static bool subdivide_1_to_9(Mesh& mesh, const RemeshOptions& options) {
    SubdivideOptions subdivision;
    subdivision.threads = options.threads;
    return optimized::subdivide_1_to_9(mesh, subdivision).ran;
  }
  static void remove_high_valence(Mesh& mesh, const RemeshOptions& options) {
    HighValenceOptions high;
    high.alpha = options.alpha;
    optimized::remove_high_valence(mesh, high);
  }
  static DecimateResult decimate(Mesh& mesh, const DecimateOptions& options) {
    return optimized::decimate(mesh, options);
  }
  static void enhance(Mesh& mesh, const TriangleSoup& input, const RemeshOptions& options) {
    EnhanceOptions enhancement = enhance_options<EnhanceOptions>(options);
    enhancement.threads = options.threads;
    optimized::enhance(mesh, input, enhancement);
  }
};

}  // namespace

RemeshResult remesh(const TriangleSoup& input, const RemeshOptions& options) {
  return run_remesh_pipeline<OptimizedPhases>(input, options);
}

}  // namespace mesh567::optimized
