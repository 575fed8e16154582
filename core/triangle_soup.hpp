#pragma once
//! The one exchange type between readers, writers, validation, statistics and both pipeline
//! implementations: an indexed triangle soup.

#include <array>
#include <cstdint>
#include <vector>

#include "vec3.hpp"

namespace mesh567 {

using VertexIndex = std::uint32_t;
using Triangle = std::array<VertexIndex, 3>;

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  friend constexpr bool operator==(const Rgb&, const Rgb&) = default;
};

//! Positions and counter-clockwise (outward) triangles. `colors` is either empty or holds one colour
//! per vertex. Nothing here is guaranteed to be valid: see validate.hpp for what a pipeline requires.
struct TriangleSoup {
  std::vector<Vec3> positions;
  std::vector<Triangle> triangles;
  std::vector<Rgb> colors;

  friend bool operator==(const TriangleSoup&, const TriangleSoup&) = default;
};

}  // namespace mesh567
