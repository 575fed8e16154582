// The surface stars (ALGORITHM.md §0.3) against their definitions, evaluated by brute force over the
// soup itself: both implementations call this code, so a wrong tie-break here would be invisible to
// the differential tests. Queries are drawn near the surface's vertices, where ties between stars and
// between nearest vertices actually arise.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "core/canonical_triangle.hpp"
#include "core/numeric/closest_point.hpp"
#include "core/numeric/surface_stars.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::numeric {
namespace {

double distance2(const Vec3& a, const Vec3& b) { return dot(a - b, a - b); }

//! j's star triangles, canonical corners, ascending by sorted corner triple.
std::vector<Triangle> star_of(const TriangleSoup& soup, VertexIndex j) {
  std::vector<Triangle> star;
  for (const Triangle& t : soup.triangles) {
    if (t[0] == j || t[1] == j || t[2] == j) star.push_back(canonical(t));
  }
  std::sort(star.begin(), star.end(), [](const Triangle& a, const Triangle& b) { return sorted(a) < sorted(b); });
  return star;
}

std::vector<VertexIndex> neighbours_of(const TriangleSoup& soup, VertexIndex j) {
  std::set<VertexIndex> ring;
  for (const Triangle& t : star_of(soup, j)) {
    for (const VertexIndex w : t) {
      if (w != j) ring.insert(w);
    }
  }
  return {ring.begin(), ring.end()};
}

SurfaceStars::Projection brute_project(const TriangleSoup& soup, const Vec3& q, VertexIndex j) {
  SurfaceStars::Projection best{{}, -1.0};
  for (const Triangle& t : star_of(soup, j)) {
    const Vec3 p = closest_point_on_triangle(q, soup.positions[t[0]], soup.positions[t[1]], soup.positions[t[2]]);
    if (best.distance2 < 0.0 || distance2(q, p) < best.distance2) best = {p, distance2(q, p)};
  }
  return best;
}

//! The vertex minimising (squared distance to p, index) among `candidates`.
VertexIndex brute_nearest(const TriangleSoup& soup, const Vec3& p, std::vector<VertexIndex> candidates) {
  return *std::min_element(candidates.begin(), candidates.end(), [&](VertexIndex a, VertexIndex b) {
    return std::make_pair(distance2(soup.positions[a], p), a) < std::make_pair(distance2(soup.positions[b], p), b);
  });
}

std::vector<VertexIndex> closed_star(const TriangleSoup& soup, VertexIndex j) {
  std::vector<VertexIndex> star = neighbours_of(soup, j);
  star.push_back(j);
  return star;
}

RC_GTEST_PROP(SurfaceStars, EveryQueryMatchesItsDefinition, ()) {
  const TriangleSoup soup = *verify::closed_mesh();
  const SurfaceStars stars(soup);
  const auto n = static_cast<VertexIndex>(soup.positions.size());
  for (VertexIndex j = 0; j < n; ++j) {
    const std::vector<Triangle> star = star_of(soup, j);
    RC_ASSERT(std::vector<Triangle>(stars.triangles(j).begin(), stars.triangles(j).end()) == star);
    const std::vector<VertexIndex> ring = neighbours_of(soup, j);
    RC_ASSERT(std::vector<VertexIndex>(stars.neighbours(j).begin(), stars.neighbours(j).end()) == ring);
  }
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  std::uniform_int_distribution<VertexIndex> vertex(0, n - 1);
  // Offsets on a coarse lattice make equal distances (and so the tie-breaks) common.
  std::uniform_int_distribution<int> step(-2, 2);
  for (int query = 0; query < 64; ++query) {
    const VertexIndex ca = vertex(rng);
    const VertexIndex cb = *rc::gen::element(ca, vertex(rng), neighbours_of(soup, ca).front());
    const Vec3 q = soup.positions[vertex(rng) % 2 == 0 ? ca : cb] +
                   Vec3{0.05 * step(rng), 0.05 * step(rng), 0.05 * step(rng)};

    const SurfaceStars::Projection projected = stars.project(q, ca);
    const SurfaceStars::Projection expected = brute_project(soup, q, ca);
    RC_ASSERT(projected.point == expected.point);
    RC_ASSERT(projected.distance2 == expected.distance2);

    const SurfaceStars::Nearest near = stars.nearest_in_star(ca, q);
    RC_ASSERT(near.vertex == brute_nearest(soup, q, closed_star(soup, ca)));
    RC_ASSERT(near.distance2 == distance2(soup.positions[near.vertex], q));

    const SurfaceStars::Landing landing = stars.land(q, ca, cb);
    const SurfaceStars::Projection from_a = brute_project(soup, q, ca);
    const SurfaceStars::Projection from_b = brute_project(soup, q, cb);
    const Vec3 point = from_b.distance2 < from_a.distance2 ? from_b.point : from_a.point;
    RC_ASSERT(landing.point == point);
    std::vector<VertexIndex> both = closed_star(soup, ca);
    const std::vector<VertexIndex> star_b = closed_star(soup, cb);
    both.insert(both.end(), star_b.begin(), star_b.end());
    RC_ASSERT(landing.correspondence == brute_nearest(soup, point, both));

    std::vector<VertexIndex> all(n);
    for (VertexIndex k = 0; k < n; ++k) all[k] = k;
    RC_ASSERT(stars.nearest_star_vertex(q) == brute_nearest(soup, q, all));
  }
}

TEST(SurfaceStars, LandingKeepsTheNearerCorrespondenceOverTheSmallerIndex) {
  // A flat strip (stars need no closed surface). q lies on triangle (1, 5, 4) of ca = 5's star, nearest
  // to vertex 5; the nearest vertex of cb = 0's closed star {0, 1, 3, 4} is vertex 4, farther but of
  // smaller index: the correspondence is 5.
  //
  //   3 ----- 4 ----- 5
  //   |     / |     / |
  //   |   /   |   q   |
  //   | /     | /     |
  //   0 ----- 1 ----- 2
  TriangleSoup strip;
  strip.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  strip.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  const SurfaceStars stars(strip);
  const Vec3 q{1.6, 0.95, 0.0};
  const SurfaceStars::Landing landing = stars.land(q, 5, 0);
  EXPECT_EQ(landing.point, q);
  EXPECT_EQ(landing.correspondence, 5U);
  EXPECT_EQ(stars.land(q, 0, 5).correspondence, 5U);
}

}  // namespace
}  // namespace mesh567::numeric
