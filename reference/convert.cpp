#include "reference/convert.hpp"

namespace mesh567::reference {

ConversionResult convert_to_567(Mesh& mesh, const ConvertOptions& options, const AfterPhase& after_phase) {
  return run_conversion([&] { return remove_low_valence(mesh); },
                        [&] { return subdivide_1_to_9(mesh, options.subdivide); },
                        [&] { return remove_high_valence(mesh, options.high_valence); }, after_phase);
}

}  // namespace mesh567::reference
