// surface_distance against a brute-force evaluation (every sample against every triangle), independence
// from the thread count, and known answers: a mesh against itself, against a translated copy (exactly d
// for a flat sheet moved along its normal, in (0, d] for a closed mesh), nested triangles for the
// direction convention, and a coarse icosahedron against a fine icosphere (the sagitta R - inradius).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/metrics/surface_distance.hpp"
#include "core/numeric/closest_point.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::verify {
namespace {

using metrics::SurfaceDistance;
using metrics::SurfaceDistanceOptions;
using metrics::surface_distance;

TriangleSoup translated(TriangleSoup soup, const Vec3& offset) {
  for (Vec3& p : soup.positions) p += offset;
  return soup;
}

// An n x n grid of unit squares in the plane z = 0, each split along a diagonal, normals +z.
//
//   6--7--8
//   | /| /|
//   3--4--5      (n = 2)
//   | /| /|
//   0--1--2
TriangleSoup flat_sheet(int n) {
  TriangleSoup soup;
  const auto id = [n](int i, int j) { return static_cast<VertexIndex>(j * (n + 1) + i); };
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) soup.positions.push_back({static_cast<double>(i), static_cast<double>(j), 0.0});
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      soup.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      soup.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return soup;
}

// The icosahedron with each face split into n^2 and every vertex pushed onto the unit sphere. Shared
// vertices are not merged: distances do not need connectivity.
TriangleSoup icosphere(int n) {
  const TriangleSoup base = icosahedron();
  TriangleSoup soup;
  const double step = 1.0 / n;
  for (const Triangle& t : base.triangles) {
    const Vec3& a = base.positions[t[0]];
    const Vec3 ab = base.positions[t[1]] - a;
    const Vec3 ac = base.positions[t[2]] - a;
    const auto first = static_cast<VertexIndex>(soup.positions.size());
    const auto id = [&](int i, int j) { return first + static_cast<VertexIndex>(j * (n + 1) - j * (j - 1) / 2 + i); };
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i + j <= n; ++i) {
        const Vec3 p = a + (i * step) * ab + (j * step) * ac;
        soup.positions.push_back(p / norm(p));
      }
    }
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i + j < n; ++i) {
        soup.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        if (i + j + 1 < n) soup.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  }
  return soup;
}

struct BruteForce {
  double max = 0.0;
  double integral = 0.0;
  double area = 0.0;
};

BruteForce brute_force(const TriangleSoup& from, const TriangleSoup& to, const metrics::SamplingOptions& options) {
  const metrics::SurfaceSamples samples = metrics::sample_surface(from, options);
  BruteForce result;
  for (std::size_t i = 0; i < samples.points.size(); ++i) {
    const Vec3& p = samples.points[i];
    double best = std::numeric_limits<double>::infinity();
    for (const Triangle& t : to.triangles) {
      // Canonical corner order, as the kernel's contract asks, so the distances match bit for bit.
      std::size_t first = 0;
      for (std::size_t k = 1; k < 3; ++k) {
        if (t[k] < t[first]) first = k;
      }
      const Vec3 q = numeric::closest_point_on_triangle(p, to.positions[t[first]], to.positions[t[(first + 1) % 3]],
                                                        to.positions[t[(first + 2) % 3]]);
      best = std::min(best, squared_norm(p - q));
    }
    result.max = std::max(result.max, std::sqrt(best));
    result.integral += samples.weights[i] * std::sqrt(best);
    result.area += samples.weights[i];
  }
  return result;
}

SurfaceDistanceOptions small_options(unsigned threads) {
  SurfaceDistanceOptions options;
  options.sampling.face_sample_budget = 400;
  options.threads = threads;
  return options;
}

RC_GTEST_PROP(SurfaceDistance, MatchesBruteForceOnSmallMeshes, ()) {
  const TriangleSoup a = *rc::gen::resize(25, closed_mesh());
  const TriangleSoup b = translated(*rc::gen::resize(25, closed_mesh()), {0.1, -0.2, 0.05});
  const SurfaceDistanceOptions options = small_options(2);
  const SurfaceDistance d = surface_distance(a, b, options);
  const BruteForce forward = brute_force(a, b, options.sampling);
  const BruteForce backward = brute_force(b, a, options.sampling);
  RC_ASSERT(d.forward == forward.max);
  RC_ASSERT(d.backward == backward.max);
  RC_ASSERT(d.symmetric == std::max(forward.max, backward.max));
  // The library sums with compensation, the brute force plainly: a few hundred terms differ in the last
  // few digits at most.
  const double tolerance = 1e-12 * d.symmetric;
  RC_ASSERT(std::abs(d.forward_mean - forward.integral / forward.area) <= tolerance);
  RC_ASSERT(std::abs(d.backward_mean - backward.integral / backward.area) <= tolerance);
  RC_ASSERT(std::abs(d.mean - (forward.integral + backward.integral) / (forward.area + backward.area)) <= tolerance);
  RC_ASSERT(d.mean <= d.rms * (1.0 + 1e-12));
  RC_ASSERT(d.rms <= d.symmetric * (1.0 + 1e-12));
}

RC_GTEST_PROP(SurfaceDistance, SameBitsForAnyThreadCount, ()) {
  const TriangleSoup a = *closed_mesh();
  const TriangleSoup b = *closed_mesh();
  const SurfaceDistance one = surface_distance(a, b, small_options(1));
  const SurfaceDistance three = surface_distance(a, b, small_options(3));
  RC_ASSERT(to_json(one).dump() == to_json(three).dump());
}

RC_GTEST_PROP(SurfaceDistance, AMeshAgainstItselfIsZero, ()) {
  const TriangleSoup a = *any_mesh();
  const SurfaceDistance d = surface_distance(a, a, small_options(1));
  // Face samples are rounded onto the plane of their own triangle: zero up to rounding. On the slivers of
  // a bipyramid's apex fan that rounding reaches ~1.4e-13 of the diagonal (seen), so allow 1e-12.
  RC_ASSERT(d.symmetric <= 1e-12 * d.diagonal);
  RC_ASSERT(d.rms <= 1e-12 * d.diagonal);
}

TEST(SurfaceDistance, FlatSheetMovedAlongItsNormalIsExactlyD) {
  const TriangleSoup a = flat_sheet(3);
  for (const double d : {0.25, 1.0, 7.0}) {
    const SurfaceDistance result = surface_distance(a, translated(a, {0, 0, d}), small_options(1));
    EXPECT_NEAR(result.forward, d, 1e-14);
    EXPECT_NEAR(result.backward, d, 1e-14);
    // Compensated sums of w * d over sums of w: d up to the rounding of the products.
    EXPECT_NEAR(result.mean, d, 1e-15 * d);
    EXPECT_NEAR(result.rms, d, 1e-15 * d);
    EXPECT_NEAR(result.relative, d / std::sqrt(18.0), 1e-14);
  }
}

RC_GTEST_PROP(SurfaceDistance, ClosedMeshMovedByDIsWithinD, ()) {
  const TriangleSoup a = *closed_mesh();
  const double d = *rc::gen::inRange(1, 1000) / 1000.0;
  const Vec3 direction{0.48, -0.6, 0.64};  // a unit vector
  const SurfaceDistance result = surface_distance(a, translated(a, d * direction), small_options(1));
  // Every point p of A has p + d * direction on B; a closed surface cannot slide into itself.
  RC_ASSERT(result.symmetric <= d + 1e-12);
  RC_ASSERT(result.symmetric > 0.0);
}

TEST(SurfaceDistance, ForwardMeasuresAAgainstB) {
  // A lies inside B in the same plane: every point of A is on B (forward 0), while B's corners (2, 0, 0)
  // and (0, 2, 0) are 1 away from A's (backward 1).
  //
  //   (0,2)
  //     |  .         A = the small triangle (0,0) (1,0) (0,1)
  //   (0,1)   .      B = the big one (0,0) (2,0) (0,2)
  //     |  .     .
  //   (0,0)-(1,0)-(2,0)
  TriangleSoup a;
  a.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  a.triangles = {{0, 1, 2}};
  TriangleSoup b = a;
  b.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  const SurfaceDistance d = surface_distance(a, b, small_options(1));
  EXPECT_LE(d.forward, 1e-15);
  EXPECT_EQ(d.backward, 1.0);
  EXPECT_EQ(d.symmetric, 1.0);
  EXPECT_EQ(d.relative, 1.0 / std::sqrt(2.0));
  EXPECT_EQ(d.backward_at, (Vec3{2, 0, 0}));
  EXPECT_LE(d.forward_mean, 1e-15);
  EXPECT_GT(d.backward_mean, 0.0);
  // Area-weighted over both: A (area 1/2) contributes nothing, B (area 2) its own mean.
  EXPECT_NEAR(d.mean, d.backward_mean * 2.0 / 2.5, 1e-15);
}

TEST(SurfaceDistance, CoarseIcosahedronAgainstFineIcosphereIsTheSagitta) {
  const TriangleSoup coarse = icosahedron();
  const Vec3& p0 = coarse.positions[coarse.triangles[0][0]];
  const Vec3 n = cross(coarse.positions[coarse.triangles[0][1]] - p0, coarse.positions[coarse.triangles[0][2]] - p0);
  const double inradius = dot(n, p0) / norm(n);
  ASSERT_NEAR(inradius, 0.79465447229176612, 1e-12);
  const double sagitta = 1.0 - inradius;

  const TriangleSoup fine = icosphere(16);
  const SurfaceDistance d = surface_distance(coarse, fine, small_options(2));
  // Both surfaces lie between the spheres of radius inradius and 1 and the coarse solid is inside the
  // fine one, so no point is farther than the sagitta; the fine mesh's own sagitta (about (edge / 16)^2 / 8)
  // and its vertices missing the face-centre directions lose a little.
  EXPECT_LE(d.symmetric, sagitta + 1e-12);
  EXPECT_GE(d.symmetric, sagitta - 2e-3);
  EXPECT_GE(d.forward, sagitta - 2e-3);
  EXPECT_GE(d.backward, sagitta - 2e-3);
}

TEST(SurfaceDistance, JsonHasTheDocumentedKeys) {
  const TriangleSoup a = octahedron();
  const SurfaceDistance d = surface_distance(a, translated(a, {0.5, 0, 0}), small_options(1));
  const nlohmann::json j = to_json(d);
  for (const char* key : {"forward", "backward", "symmetric", "relative", "rms", "mean"}) {
    ASSERT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["forward"].get<double>(), d.forward);
  EXPECT_EQ(j["symmetric"].get<double>(), d.symmetric);
  EXPECT_EQ(j["rms"].get<double>(), d.rms);
  EXPECT_EQ(j["forward_samples"].get<std::uint64_t>(), d.forward_samples);
  EXPECT_EQ(j["backward_at"][0].get<double>(), d.backward_at.x);
}

TEST(SurfaceDistance, RejectsUnmeasurableMeshes) {
  EXPECT_THROW(surface_distance(TriangleSoup{}, octahedron()), std::invalid_argument);
  EXPECT_THROW(surface_distance(octahedron(), TriangleSoup{}), std::invalid_argument);
}

}  // namespace
}  // namespace mesh567::verify
