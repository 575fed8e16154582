// Geometry enhancement: connectivity is untouched, feature vertices stay where they are, and afterwards
// every vertex lies on the input surface (checked by brute force over all input triangles). The last
// property runs the whole reference pipeline (conversion, pinned decimation, enhancement).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <map>
#include <random>

#include "core/numeric/closest_point.hpp"
#include "core/validate.hpp"
#include "reference/convert.hpp"
#include "reference/decimate.hpp"
#include "reference/enhance.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::reference {
namespace {

double bounding_box_diagonal(const TriangleSoup& soup) {
  Vec3 lo = soup.positions.front();
  Vec3 hi = soup.positions.front();
  for (const Vec3& p : soup.positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return norm(hi - lo);
}

double distance_to_surface(const Vec3& p, const TriangleSoup& surface) {
  double best = std::numeric_limits<double>::infinity();
  for (const Triangle& t : surface.triangles) {
    const Vec3 c = numeric::closest_point_on_triangle(p, surface.positions[t[0]], surface.positions[t[1]],
                                                      surface.positions[t[2]]);
    best = std::min(best, norm(p - c));
  }
  return best;
}

double mean_edge_length(const TriangleSoup& soup) {
  double sum = 0.0;
  for (const Triangle& t : soup.triangles) {
    for (std::size_t i = 0; i < 3; ++i) sum += norm(soup.positions[t[i]] - soup.positions[t[(i + 1) % 3]]);
  }
  return sum / static_cast<double>(3 * soup.triangles.size());
}

//! Everything enhancement promises (ALGORITHM.md 5.6), for a mesh whose vertex i < input size was input
//! vertex i.
void check_enhanced(const TriangleSoup& before, const TriangleSoup& after, const TriangleSoup& input,
                    const std::vector<Mesh::VertexHandle>& live, const std::vector<bool>& feature) {
  RC_ASSERT(after.triangles == before.triangles);
  const double tolerance = 1e-9 * bounding_box_diagonal(input);
  for (std::size_t k = 0; k < after.positions.size(); ++k) {
    const std::size_t original = static_cast<std::size_t>(live[k].idx());
    if (original < feature.size() && feature[original]) RC_ASSERT(after.positions[k] == input.positions[original]);
    RC_ASSERT(distance_to_surface(after.positions[k], input) <= tolerance);
  }
}

std::vector<Mesh::VertexHandle> live_vertices(const Mesh& mesh) {
  std::vector<Mesh::VertexHandle> live;
  for (const auto v : mesh.vertices()) live.push_back(v);
  return live;
}

TEST(FeatureVertices, TetrahedronCornersAreFeaturesBelowOneThirdOnly) {
  // Any two faces of the regular tetrahedron have unit normals with dot product exactly -1/3.
  const TriangleSoup tetrahedron = verify::tetrahedron();
  EXPECT_EQ(feature_vertices(tetrahedron, 0.15), std::vector<bool>(4, true));
  EXPECT_EQ(feature_vertices(tetrahedron, -0.33), std::vector<bool>(4, true));
  EXPECT_EQ(feature_vertices(tetrahedron, -0.34), std::vector<bool>(4, false));
}

TEST(FeatureVertices, SmoothSurfaceHasNone) {
  const std::vector<bool> feature = feature_vertices(verify::ellipsoid(12), 0.15);
  EXPECT_EQ(std::count(feature.begin(), feature.end(), true), 0);
}

RC_GTEST_PROP(Enhance, JitteredMeshReturnsOntoTheSurface, ()) {
  const TriangleSoup input = *verify::closed_mesh();
  const double rigidity = *rc::gen::element(0.15, 0.5, 0.9);
  const std::vector<bool> feature = feature_vertices(input, rigidity);
  Mesh mesh = to_openmesh(input);
  // Move every non-feature vertex off the surface by up to a fifth of the mean edge length.
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  std::uniform_real_distribution<double> offset(-0.2 * mean_edge_length(input), 0.2 * mean_edge_length(input));
  for (const auto v : mesh.vertices()) {
    if (feature[static_cast<std::size_t>(v.idx())]) continue;
    mesh.set_point(v, mesh.point(v) + Mesh::Point(offset(rng), offset(rng), offset(rng)));
  }
  const TriangleSoup before = to_soup(mesh);
  EnhanceOptions options;
  options.rigidity = rigidity;
  options.iterations = *rc::gen::inRange(1, 12);
  const EnhanceResult result = enhance(mesh, input, options);
  RC_ASSERT(result.iterations == static_cast<std::size_t>(options.iterations));
  RC_ASSERT(result.fixed_vertices == static_cast<std::size_t>(std::count(feature.begin(), feature.end(), true)));
  check_enhanced(before, to_soup(mesh), input, live_vertices(mesh), feature);
}

RC_GTEST_PROP(Enhance, WholeReferencePipelineEndsOnTheSurface, ()) {
  const TriangleSoup input = *rc::gen::resize(25, verify::closed_mesh());
  const std::vector<bool> feature = feature_vertices(input, 0.15);
  Mesh mesh = to_openmesh(input);
  convert_to_567(mesh);
  DecimateOptions decimate_options;
  decimate_options.target_faces = input.triangles.size();
  decimate_options.pinned = feature;
  const DecimateResult decimated = decimate(mesh, decimate_options);
  const TriangleSoup before = to_soup(mesh);
  enhance(mesh, input, {});
  const TriangleSoup after = to_soup(mesh);
  RC_ASSERT(validate(before).valid);
  // Not promised (ALGORITHM.md 5.7): projection can pull neighbours onto one point near a sharp corner.
  RC_CLASSIFY(!validate(after).valid, "enhanced mesh has a zero-area face");
  check_enhanced(before, after, input, live_vertices(mesh), feature);
  RC_TAG(decimated.stop_reason);
}

RC_GTEST_PROP(Enhance, ResultDependsOnVertexIndicesAndPositionsOnly, ()) {
  const TriangleSoup input = *verify::closed_mesh();
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  std::uniform_real_distribution<double> offset(-0.2 * mean_edge_length(input), 0.2 * mean_edge_length(input));
  const std::vector<bool> feature = feature_vertices(input, 0.15);
  TriangleSoup moved = input;
  for (std::size_t i = 0; i < moved.positions.size(); ++i) {
    if (!feature[i]) moved.positions[i] = moved.positions[i] + Vec3{offset(rng), offset(rng), offset(rng)};
  }
  // The same surfaces with faces listed in another order and from another first corner.
  const auto shuffled = [&rng](TriangleSoup soup) {
    std::shuffle(soup.triangles.begin(), soup.triangles.end(), rng);
    for (Triangle& t : soup.triangles) std::rotate(t.begin(), t.begin() + static_cast<long>(rng() % 3), t.end());
    return soup;
  };
  Mesh a = to_openmesh(moved);
  Mesh b = to_openmesh(shuffled(moved));
  enhance(a, input);
  enhance(b, shuffled(input));
  RC_ASSERT(to_soup(a) == to_soup(b));
}

TEST(Enhance, UnreferencedInputVertexIsNeverACorrespondence) {
  // A stray input vertex right next to the mesh vertex must not capture it: it has no triangles.
  TriangleSoup input = verify::icosahedron();
  const Vec3 stray = input.positions[3] * 1.5;
  input.positions.push_back(stray);
  TriangleSoup shape = verify::icosahedron();
  shape.positions[3] = stray;
  Mesh mesh = to_openmesh(shape);
  enhance(mesh, input);
  EXPECT_LE(distance_to_surface(to_vec3(mesh.point(Mesh::VertexHandle(3))), input), 1e-12);
}

TEST(Enhance, RejectsAFeatureVertexThatMoved) {
  const TriangleSoup input = verify::tetrahedron();
  Mesh mesh = to_openmesh(input);
  mesh.set_point(Mesh::VertexHandle(2), mesh.point(Mesh::VertexHandle(2)) * 1.01);
  EXPECT_THROW(enhance(mesh, input), std::invalid_argument);
}

TEST(Enhance, RejectsNegativeIterations) {
  Mesh mesh = to_openmesh(verify::icosahedron());
  EnhanceOptions options;
  options.iterations = -1;
  EXPECT_THROW(enhance(mesh, verify::icosahedron(), options), std::invalid_argument);
}

TEST(Enhance, ZeroIterationsChangeNothing) {
  const TriangleSoup input = verify::ellipsoid(6);
  Mesh mesh = to_openmesh(input);
  mesh.set_point(Mesh::VertexHandle(7), mesh.point(Mesh::VertexHandle(7)) * 1.1);
  const TriangleSoup before = to_soup(mesh);
  EnhanceOptions options;
  options.iterations = 0;
  enhance(mesh, input, options);
  EXPECT_EQ(to_soup(mesh), before);
}

TEST(Enhance, FineMeshOverCoarseSurfaceIsFast) {
  // 200K vertices near (not on) a 4K-vertex ellipsoid: the first correspondences come from the grid.
  const TriangleSoup input = verify::ellipsoid(32);
  TriangleSoup fine = verify::ellipsoid(224);
  for (Vec3& p : fine.positions) p = p * 1.01;
  Mesh mesh = to_openmesh(fine);
  const auto start = std::chrono::steady_clock::now();
  const EnhanceResult result = enhance(mesh, input, {});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("enhanced %zu vertices in %.2f s\n", mesh.n_vertices(), seconds);
  EXPECT_EQ(result.iterations, 10U);
  // Spot-check the surface condition by brute force on every 997th vertex.
  const double tolerance = 1e-9 * bounding_box_diagonal(input);
  for (std::size_t i = 0; i < mesh.n_vertices(); i += 997) {
    EXPECT_LE(distance_to_surface(to_vec3(mesh.point(Mesh::VertexHandle(static_cast<int>(i)))), input), tolerance);
  }
}

}  // namespace
}  // namespace mesh567::reference
