#include "optimized/convert.hpp"

#include <utility>
#include <vector>

namespace mesh567::optimized {

ConversionResult convert_to_567(HalfEdgeMesh& mesh, const ConvertOptions& options) {
  ConversionResult result;
  result.low_valence = remove_low_valence(mesh);
  // Subdivision knows every valence after it (§2.3), so the valences are counted once, on the small mesh.
  std::vector<Index> valence = mesh.valences();
  result.subdivide = subdivide_1_to_9(mesh, valence, options.subdivide);
  result.high_valence = remove_high_valence(mesh, std::move(valence), options.high_valence);
  return result;
}

}  // namespace mesh567::optimized
