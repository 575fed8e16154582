// Decimation's checking mode catches a wrong cached valence (optimized/cached_valences.hpp): a cache
// that agrees with the mesh passes, one wrong entry is reported even when the wrong value is itself a
// legal 5-6-7 valence, and a vertex outside 5..7 is reported even when the cache agrees with it.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "optimized/cached_valences.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::optimized {
namespace {

std::vector<std::uint8_t> valences(const HalfEdgeMesh& mesh) {
  std::vector<std::uint8_t> cached(mesh.vertex_slots(), 0);
  for (Index v = 0; v < mesh.vertex_slots(); ++v) cached[v] = static_cast<std::uint8_t>(mesh.valence(v));
  return cached;
}

TEST(OptimizedCachedValences, AgreeingCachePasses) {
  const HalfEdgeMesh icosahedron = HalfEdgeMesh::from_soup(verify::icosahedron());
  EXPECT_EQ(cached_valence_problem(icosahedron, valences(icosahedron)), "");
}

TEST(OptimizedCachedValences, WrongCachedValenceInsideTheRangeIsReported) {
  const HalfEdgeMesh icosahedron = HalfEdgeMesh::from_soup(verify::icosahedron());  // every valence 5
  std::vector<std::uint8_t> cached = valences(icosahedron);
  cached[7] = 6;
  EXPECT_EQ(cached_valence_problem(icosahedron, cached), "vertex 7 has valence 5, cached 6");
}

TEST(OptimizedCachedValences, ValenceOutsideTheRangeIsReportedEvenWhenCached) {
  const HalfEdgeMesh tetrahedron = HalfEdgeMesh::from_soup(verify::tetrahedron());  // every valence 3
  EXPECT_EQ(cached_valence_problem(tetrahedron, valences(tetrahedron)), "vertex 0 has valence 3, cached 3");
}

}  // namespace
}  // namespace mesh567::optimized
