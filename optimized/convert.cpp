#include "optimized/convert.hpp"

namespace mesh567::optimized {

ConversionResult convert_to_567(HalfEdgeMesh& mesh, const ConvertOptions& options) {
  ConversionResult result;
  result.low_valence = remove_low_valence(mesh);
  result.subdivide = subdivide_1_to_9(mesh, options.subdivide);
  result.high_valence = remove_high_valence(mesh, options.high_valence);
  return result;
}

}  // namespace mesh567::optimized
