// Decimation of converted (5-6-7) meshes back to the original face count: the optimized 5-6-7
// decimation, the reference on small inputs, and two peers on the very same mesh and target — OpenMesh's
// DecimaterT with ModQuadricT and meshoptimizer's meshopt_simplify (which need not keep 5-6-7). Sizes
// run from ~10K to ~4.7M input faces for the Complexity() fit; the ~9M -> 1M case is the goal's.
#include <benchmark/benchmark.h>
#include <meshoptimizer.h>

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <map>

#include "bench/inputs.hpp"
#include "optimized/convert.hpp"
#include "optimized/decimate.hpp"
#include "reference/decimate.hpp"

namespace mesh567::bench {
namespace {

struct Input {
  TriangleSoup converted;
  std::size_t target = 0;
};

// The irregular sphere of `faces` faces, converted; decimation goes back to `faces`.
const Input& converted_sphere(std::size_t faces) {
  static std::map<std::size_t, Input> cache;
  auto it = cache.find(faces);
  if (it != cache.end()) return it->second;
  const TriangleSoup original = irregular_sphere(faces);
  optimized::HalfEdgeMesh mesh = optimized::HalfEdgeMesh::from_soup(original);
  optimized::convert_to_567(mesh);
  return cache.emplace(faces, Input{mesh.to_soup(), original.triangles.size()}).first->second;
}

void report(benchmark::State& state, const Input& input, std::size_t faces_after) {
  const auto removed = static_cast<double>(input.converted.triangles.size() - faces_after);
  state.counters["input_faces"] = static_cast<double>(input.converted.triangles.size());
  state.counters["output_faces"] = static_cast<double>(faces_after);
  state.counters["removed_faces_per_s"] = benchmark::Counter(removed, benchmark::Counter::kIsIterationInvariantRate);
  state.SetComplexityN(static_cast<benchmark::IterationCount>(removed));
}

void BM_DecimateOptimized(benchmark::State& state) {
  const Input& input = converted_sphere(static_cast<std::size_t>(state.range(0)));
  const optimized::HalfEdgeMesh base = optimized::HalfEdgeMesh::from_soup(input.converted);
  optimized::DecimateOptions options;
  options.target_faces = input.target;
  optimized::HalfEdgeMesh mesh;
  for (auto _ : state) {
    state.PauseTiming();
    mesh = base;
    state.ResumeTiming();
    optimized::decimate(mesh, options);
  }
  report(state, input, mesh.live_faces());
}

void BM_DecimateReference(benchmark::State& state) {
  const Input& input = converted_sphere(static_cast<std::size_t>(state.range(0)));
  const reference::Mesh base = reference::to_openmesh(input.converted);
  reference::DecimateOptions options;
  options.target_faces = input.target;
  reference::Mesh mesh;
  std::size_t faces = 0;
  for (auto _ : state) {
    state.PauseTiming();
    mesh = base;
    state.ResumeTiming();
    faces = reference::decimate(mesh, options).faces_after;
  }
  report(state, input, faces);
}

void BM_DecimateOpenMeshQuadric(benchmark::State& state) {
  using Mesh = reference::Mesh;
  const Input& input = converted_sphere(static_cast<std::size_t>(state.range(0)));
  const Mesh base = reference::to_openmesh(input.converted);
  Mesh mesh;
  std::size_t faces = 0;
  for (auto _ : state) {
    state.PauseTiming();
    mesh = base;
    state.ResumeTiming();
    OpenMesh::Decimater::DecimaterT<Mesh> decimater(mesh);
    OpenMesh::Decimater::ModQuadricT<Mesh>::Handle quadric;
    decimater.add(quadric);
    decimater.initialize();
    const std::size_t collapses = decimater.decimate_to_faces(0, input.target);
    faces = input.converted.triangles.size() - 2 * collapses;
  }
  report(state, input, faces);
}

void BM_MeshoptSimplify(benchmark::State& state) {
  const Input& input = converted_sphere(static_cast<std::size_t>(state.range(0)));
  std::vector<float> positions;
  for (const Vec3& p : input.converted.positions) {
    positions.insert(positions.end(), {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
  }
  std::vector<unsigned int> indices;
  for (const Triangle& t : input.converted.triangles) indices.insert(indices.end(), t.begin(), t.end());
  std::vector<unsigned int> out(indices.size());
  std::size_t count = 0;
  for (auto _ : state) {
    count = meshopt_simplify(out.data(), indices.data(), indices.size(), positions.data(), input.converted.positions.size(),
                             3 * sizeof(float), 3 * input.target, 1.0f, 0, nullptr);
    benchmark::DoNotOptimize(out.data());
  }
  report(state, input, count / 3);
}

BENCHMARK(BM_DecimateOptimized)->RangeMultiplier(4)->Range(1 << 10, 1 << 19)->Complexity(benchmark::oN)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DecimateOptimized)->Arg(1000000)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DecimateReference)->RangeMultiplier(4)->Range(1 << 10, 1 << 12)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DecimateOpenMeshQuadric)->RangeMultiplier(4)->Range(1 << 10, 1 << 19)->Complexity(benchmark::oNLogN)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MeshoptSimplify)->RangeMultiplier(4)->Range(1 << 10, 1 << 19)->Complexity(benchmark::oN)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MeshoptSimplify)->Arg(1000000)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace mesh567::bench

BENCHMARK_MAIN();
