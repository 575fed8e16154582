#include "verify/support/stress_meshes.hpp"

#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::verify {

std::vector<std::pair<std::string, TriangleSoup>> stress_meshes() {
  std::vector<std::pair<std::string, TriangleSoup>> cases{
      {"tetrahedron", tetrahedron()}, {"octahedron", octahedron()}, {"icosahedron", icosahedron()},
      {"ellipsoid", ellipsoid(3)},    {"torus", torus(7, 3)},      {"pretzel 3", pretzel(3, 1)}};
  for (int apex : {3, 4, 5, 7, 8, 9, 10, 11, 50, 200}) cases.emplace_back("bipyramid " + std::to_string(apex), bipyramid(apex));
  return cases;
}

}  // namespace mesh567::verify
