#include "core/generate/generate_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/generate/closed_meshes.hpp"

namespace mesh567::generate {
namespace {

constexpr std::size_t kMaxEdits = 400;

int rounded_root(double value) { return static_cast<int>(std::lround(std::sqrt(value))); }

//! The base surface of a genus whose face count is nearest to `faces` among its resolutions.
TriangleSoup sized_base(int genus, std::size_t faces) {
  const double wanted = static_cast<double>(faces);
  if (genus == 0) return ellipsoid(std::max(1, rounded_root(wanted / 8.0)));  // 8 s² faces
  if (genus == 1) {
    // 2·m·n faces with m ≈ 2n keeps the quads near square on radii 1 and 0.35.
    const int minor = std::max(3, rounded_root(wanted / 4.0));
    const int major = std::max(3, static_cast<int>(std::lround(wanted / (2.0 * minor))));
    return torus(major, minor);
  }
  const double at_one = static_cast<double>(pretzel(genus, 1).triangles.size());
  return pretzel(genus, std::max(1, rounded_root(wanted / at_one)));
}

int edits_for(std::size_t faces) { return static_cast<int>(std::min(kMaxEdits, std::max<std::size_t>(1, faces / 4))); }

TriangleSoup random_mesh(int genus, std::size_t faces, std::mt19937_64& rng) {
  return shuffled(randomly_edited(sized_base(genus, faces), edits_for(faces), rng), rng);
}

}  // namespace

const char* family_name(Family family) {
  switch (family) {
    case Family::random:
      return "random";
    case Family::tetrahedron:
      return "tetrahedron";
    case Family::octahedron:
      return "octahedron";
    case Family::icosahedron:
      return "icosahedron";
    case Family::bipyramid:
      return "bipyramid";
    case Family::low_cluster:
      return "low-cluster";
    case Family::high_cluster:
      return "high-cluster";
    case Family::components:
      return "components";
  }
  return "unknown";
}

TriangleSoup generate_mesh(const GenerateOptions& options) {
  if (options.genus < 0) throw std::invalid_argument("generate_mesh: negative genus");
  if (options.faces == 0) throw std::invalid_argument("generate_mesh: zero faces");
  std::mt19937_64 rng(options.seed);
  switch (options.family) {
    case Family::tetrahedron:
      return tetrahedron();
    case Family::octahedron:
      return octahedron();
    case Family::icosahedron:
      return icosahedron();
    case Family::bipyramid:
      return bipyramid(static_cast<int>(std::clamp<std::size_t>(options.faces / 2, 3, 1'000'000)));
    case Family::low_cluster: {
      const int splits = 1 + static_cast<int>(draw(rng, 59));
      return shuffled(with_low_valence_cluster(sized_base(options.genus, options.faces), splits, rng), rng);
    }
    case Family::high_cluster: {
      const int centres = 2 + static_cast<int>(draw(rng, 3));
      const int collapses = 1 + static_cast<int>(draw(rng, 79));
      return shuffled(with_high_valence_cluster(sized_base(options.genus, options.faces), centres, collapses, rng),
                      rng);
    }
    case Family::components: {
      const std::size_t count = 2 + draw(rng, 2);
      std::vector<TriangleSoup> parts;
      for (std::size_t i = 0; i < count; ++i) {
        const int genus = static_cast<int>(draw(rng, static_cast<std::size_t>(options.genus) + 1));
        parts.push_back(random_mesh(genus, std::max<std::size_t>(1, options.faces / count), rng));
      }
      return side_by_side(parts);
    }
    case Family::random:
      break;
  }
  return random_mesh(options.genus, options.faces, rng);
}

}  // namespace mesh567::generate
