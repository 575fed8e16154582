#include "optimized/convert.hpp"

#include <utility>
#include <vector>

namespace mesh567::optimized {

ConversionResult convert_to_567(HalfEdgeMesh& mesh, const ConvertOptions& options, const AfterPhase& after_phase) {
  // Subdivision knows every valence after it (§2.3), so the valences are counted once, on the small mesh,
  // and handed on to high-valence removal.
  std::vector<Index> valence;
  return run_conversion([&] { return remove_low_valence(mesh); },
                        [&] {
                          valence = mesh.valences();
                          return subdivide_1_to_9(mesh, valence, options.subdivide);
                        },
                        [&] { return remove_high_valence(mesh, std::move(valence), options.high_valence); },
                        after_phase);
}

}  // namespace mesh567::optimized
