// The thread count never changes a result. parallel_for covers [0, n) exactly once, in ascending
// contiguous ranges, and rethrows the lowest range's exception after every range ran. With 1, 2, 3 and 8
// threads, optimized::subdivide_1_to_9 builds the same arrays (down to every vertex's outgoing
// half-edge), and optimized::enhance (parallel first correspondences and proposals) and
// optimized::remesh give the same bits — positions, faces, stop reason, per-stage counts, enhancement
// report — on generated meshes of genus 0-10, the stress families, several components, fixed meshes of
// several genera large enough to be split over threads, and app/sample/eight.off; and that output is
// still the reference's.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/io/read_mesh.hpp"
#include "optimized/convert.hpp"
#include "optimized/enhance.hpp"
#include "optimized/low_valence.hpp"
#include "optimized/parallel_for.hpp"
#include "optimized/remesh.hpp"
#include "optimized/subdivide.hpp"
#include "reference/remesh.hpp"
#include "verify/optimized/differential.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/mesh_invariants.hpp"
#include "verify/support/sharp_box.hpp"

namespace mesh567::optimized {
namespace {

constexpr unsigned kThreadCounts[] = {1, 2, 3, 8};

// ---- parallel_for ---------------------------------------------------------------------------------

std::vector<std::pair<std::size_t, std::size_t>> ranges_of(std::size_t n, unsigned threads, std::size_t min_range) {
  std::mutex mutex;
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  parallel_for(n, threads, min_range, [&](std::size_t begin, std::size_t end) {
    const std::lock_guard<std::mutex> lock(mutex);
    ranges.emplace_back(begin, end);
  });
  std::sort(ranges.begin(), ranges.end());
  return ranges;
}

TEST(ParallelFor, SplitsIntoContiguousRangesCoveringEveryIndexOnce) {
  for (const std::size_t n : {0UL, 1UL, 2UL, 7UL, 255UL, 256UL, 257UL, 1000UL, 4097UL}) {
    for (const unsigned threads : {1U, 2U, 3U, 8U, 64U}) {
      for (const std::size_t min_range : {0UL, 1UL, 256UL}) {
        SCOPED_TRACE("n " + std::to_string(n) + ", threads " + std::to_string(threads) + ", min_range " +
                     std::to_string(min_range));
        const auto ranges = ranges_of(n, threads, min_range);
        if (n == 0) {
          EXPECT_TRUE(ranges.empty());
          continue;
        }
        const std::size_t most = min_range > 1 ? (n + min_range - 1) / min_range : n;
        EXPECT_EQ(ranges.size(), std::min<std::size_t>(threads, most));
        std::size_t next = 0;
        for (const auto& [begin, end] : ranges) {
          EXPECT_EQ(begin, next);
          EXPECT_LT(begin, end);
          // Nearly equal lengths: no range is more than one longer than another.
          EXPECT_LE(end - begin, n / ranges.size() + 1);
          EXPECT_GE(end - begin, n / ranges.size());
          next = end;
        }
        EXPECT_EQ(next, n);
      }
    }
  }
}

TEST(ParallelFor, ZeroThreadsMeansEveryCore) {
  EXPECT_GE(thread_count(0), 1U);
  EXPECT_EQ(thread_count(3), 3U);
  EXPECT_EQ(ranges_of(1000, 0, 1).size(), std::min<std::size_t>(thread_count(0), 1000));
}

TEST(ParallelFor, RethrowsTheLowestRangesExceptionAfterEveryRangeRan) {
  std::atomic<int> ran{0};
  try {
    parallel_for(8, 4, 1, [&](std::size_t begin, std::size_t) {
      ++ran;
      if (begin >= 2) throw std::runtime_error("range at " + std::to_string(begin));
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "range at 2");
  }
  EXPECT_EQ(ran.load(), 4);
}

// ---- subdivision ----------------------------------------------------------------------------------

// The first difference between two meshes' arrays: sizes, every vertex's position (bits) and outgoing
// half-edge, every half-edge's next, tip and face, every face's half-edge.
std::string array_difference(const HalfEdgeMesh& a, const HalfEdgeMesh& b) {
  if (a.vertex_slots() != b.vertex_slots() || a.halfedge_slots() != b.halfedge_slots() ||
      a.face_slots() != b.face_slots()) {
    return "array sizes differ";
  }
  for (Index v = 0; v < a.vertex_slots(); ++v) {
    if (a.out(v) != b.out(v)) return "outgoing half-edge of vertex " + std::to_string(v);
    if (std::memcmp(&a.position(v), &b.position(v), sizeof(Vec3)) != 0) return "position " + std::to_string(v);
  }
  for (Index h = 0; h < a.halfedge_slots(); ++h) {
    if (a.next(h) != b.next(h) || a.tip(h) != b.tip(h) || a.face(h) != b.face(h)) {
      return "half-edge " + std::to_string(h);
    }
  }
  for (Index f = 0; f < a.face_slots(); ++f) {
    if (a.face_halfedge(f) != b.face_halfedge(f)) return "half-edge of face " + std::to_string(f);
  }
  return {};
}

// Forced subdivision after low-valence removal (so that there are tombstones): the same arrays and
// report for every thread count, and a valid mesh.
std::string compare_subdivision_thread_counts(const TriangleSoup& input) {
  HalfEdgeMesh base = HalfEdgeMesh::from_soup(input);
  remove_low_valence(base);
  HalfEdgeMesh first = base;
  const SubdivideResult first_result = subdivide_1_to_9(first, {.force = true, .threads = kThreadCounts[0]});
  if (auto problem = first.validate(); !problem.empty()) return problem;
  for (const unsigned threads : kThreadCounts) {
    if (threads == kThreadCounts[0]) continue;
    HalfEdgeMesh mesh = base;
    const SubdivideResult result = subdivide_1_to_9(mesh, {.force = true, .threads = threads});
    const std::string at = std::to_string(threads) + " threads: ";
    if (auto d = array_difference(mesh, first); !d.empty()) return at + d;
    if (result.ran != first_result.ran || result.vertices_added != first_result.vertices_added ||
        result.faces_after != first_result.faces_after) {
      return at + "subdivision report differs";
    }
  }
  return {};
}

RC_GTEST_PROP(OptimizedThreads, SubdivisionSameArraysForAnyThreadCount, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(40), verify::any_mesh());
  RC_ASSERT(compare_subdivision_thread_counts(input) == "");
}

TEST(OptimizedThreads, SubdivisionSameArraysForAnyThreadCountOnLargeMeshes) {
  // Over 4096 vertices, edges and faces (subdivision's smallest range per thread), so that every loop
  // is split; the bipyramid's apices have valence 6000.
  for (const auto& [name, soup] : std::vector<std::pair<std::string, TriangleSoup>>{
           {"ellipsoid 50 (genus 0)", verify::ellipsoid(50)},
           {"pretzel 3 (genus 3)", verify::pretzel(3, 12)},
           {"bipyramid 6000", verify::bipyramid(6000)}}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(compare_subdivision_thread_counts(soup), "");
  }
}

// ---- the pipeline ---------------------------------------------------------------------------------

// The first difference between two runs: soups bit for bit, stop reason, subdivision flag, per-stage
// names and counts (never the seconds).
std::string run_difference(const RemeshResult& a, const RemeshResult& b) {
  if (auto d = verify::first_difference(a.mesh, b.mesh); !d.empty()) return d;
  if (a.stop_reason != b.stop_reason) return "stop reason " + a.stop_reason + " vs " + b.stop_reason;
  if (a.subdivided != b.subdivided) return "subdivided flag differs";
  if (a.stages.size() != b.stages.size()) return "stage count differs";
  for (std::size_t i = 0; i < a.stages.size(); ++i) {
    if (a.stages[i].name != b.stages[i].name || a.stages[i].vertices != b.stages[i].vertices ||
        a.stages[i].faces != b.stages[i].faces) {
      return "stage " + b.stages[i].name + " report differs";
    }
  }
  return {};
}

// optimized::remesh with every thread count of kThreadCounts against the first, and (when asked) the
// first against reference::remesh.
std::string compare_thread_counts(const TriangleSoup& input, RemeshOptions options, bool against_reference) {
  options.threads = kThreadCounts[0];
  const RemeshResult first = remesh(input, options);
  for (const unsigned threads : kThreadCounts) {
    if (threads == kThreadCounts[0]) continue;
    options.threads = threads;
    if (auto d = run_difference(remesh(input, options), first); !d.empty()) {
      return std::to_string(threads) + " threads: " + d;
    }
  }
  if (against_reference) {
    if (auto d = run_difference(first, reference::remesh(input, options)); !d.empty()) return "reference: " + d;
  }
  return {};
}

// enhance() alone on the converted mesh (phases 1-3 keep every input vertex at its input position, so
// the input's features are where enhance expects them): positions and report for every thread count.
std::string compare_enhance_thread_counts(const TriangleSoup& input, double rigidity, EnhanceOptions options) {
  const InputSurface surface(input, rigidity);
  HalfEdgeMesh converted = HalfEdgeMesh::from_soup(input);
  convert_to_567(converted);
  HalfEdgeMesh first = converted;
  options.threads = kThreadCounts[0];
  const EnhanceResult first_result = enhance(first, surface, options);
  for (const unsigned threads : kThreadCounts) {
    if (threads == kThreadCounts[0]) continue;
    HalfEdgeMesh mesh = converted;
    options.threads = threads;
    const EnhanceResult result = enhance(mesh, surface, options);
    const std::string at = std::to_string(threads) + " threads: ";
    if (auto d = verify::first_difference(mesh.to_soup(), first.to_soup()); !d.empty()) return at + d;
    if (result != first_result) return at + "enhancement report differs";
  }
  return {};
}

RemeshOptions random_options(std::size_t faces) {
  RemeshOptions options;
  if (*rc::gen::arbitrary<bool>()) options.target_faces = *rc::gen::inRange<std::size_t>(0, 4 * faces + 1);
  options.decimate = *rc::gen::weightedElement<bool>({{4, true}, {1, false}});
  options.rigidity = *rc::gen::element(0.15, 0.5, -1.0);
  options.smooth_speed = *rc::gen::element(0.1, 0.5, 1.0);
  options.iterations = *rc::gen::inRange(1, 5);
  return options;
}

RC_GTEST_PROP(OptimizedThreads, RemeshSameBitsForAnyThreadCount, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(40), verify::any_mesh());
  const RemeshOptions options = random_options(input.triangles.size());
  RC_CLASSIFY(remesh(input, options).mesh.positions.size() >= 512, "enhancement split over threads");
  RC_ASSERT(compare_thread_counts(input, options, false) == "");
}

RC_GTEST_PROP(OptimizedThreads, EnhanceSameBitsForAnyThreadCount, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(40), verify::any_mesh());
  const double rigidity = *rc::gen::element(0.15, 0.5, -1.0);
  EnhanceOptions options;
  options.speed = *rc::gen::element(0.1, 0.5, 1.0);
  options.iterations = *rc::gen::inRange(1, 5);
  RC_CLASSIFY(input.triangles.size() >= 128, "enhancement split over threads");  // 9x the faces, 1/2 the vertices
  RC_ASSERT(compare_enhance_thread_counts(input, rigidity, options) == "");
}

// Meshes of several genera whose output has more than 256 vertices (enhancement's smallest range per
// thread), so that 2, 3 and 8 threads really split it, and the icosahedron, which is not split; the box
// has crease vertices (ALGORITHM.md 5.2) along all its edges.
std::vector<std::pair<std::string, TriangleSoup>> fixed_meshes() {
  return {{"ellipsoid 16 (genus 0)", verify::ellipsoid(16)},
          {"torus 40x14 (genus 1)", verify::torus(40, 14)},
          {"pretzel 2 (genus 2)", verify::pretzel(2, 3)},
          {"pretzel 5 (genus 5)", verify::pretzel(5, 2)},
          {"bipyramid 200", verify::bipyramid(200)},
          {"icosahedron", verify::icosahedron()},
          {"ellipsoid and torus", verify::disjoint_union(verify::ellipsoid(12), verify::torus(32, 10), {4, 0, 0})},
          {"eight.off", read_mesh(std::string(MESH567_SOURCE_DIR) + "/app/sample/eight.off").soup},
          {"box with crease vertices", verify::sharp_box({0, 0.3, 1, 1.2, 2, 2.9, 3.5, 4, 5}, {0, 0.5, 0.7, 1.6, 2, 2.4, 3},
                                                         {0, 0.2, 1, 1.1, 2})}};
}

TEST(OptimizedThreads, RemeshSameBitsForAnyThreadCountOnFixedMeshesAndMatchesReference) {
  for (const auto& [name, soup] : fixed_meshes()) {
    SCOPED_TRACE(name);
    EXPECT_EQ(compare_thread_counts(soup, {}, true), "");
  }
}

TEST(OptimizedThreads, EnhanceSameBitsForAnyThreadCountOnFixedMeshes) {
  for (const auto& [name, soup] : fixed_meshes()) {
    SCOPED_TRACE(name);
    EXPECT_EQ(compare_enhance_thread_counts(soup, RemeshOptions{}.rigidity, {}), "");
  }
}

}  // namespace
}  // namespace mesh567::optimized
