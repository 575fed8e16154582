// Conversion to 5-6-7 (low-valence removal, 1-to-9 subdivision, high-valence removal) on irregular
// geodesic spheres, a noisy torus and CGAL meshes: the optimized implementation at every size, the
// reference beside it on the small inputs. Counter output_faces_per_s is the goal's unit.
#include <benchmark/benchmark.h>

#include <map>

#include "bench/inputs.hpp"
#include "optimized/convert.hpp"
#include "reference/convert.hpp"
#ifdef MESH567_BENCH_PRETZEL
#include "verify/support/closed_mesh_generators.hpp"
#endif

namespace mesh567::bench {
namespace {

const TriangleSoup& sphere(std::size_t faces) {
  static std::map<std::size_t, TriangleSoup> cache;
  auto it = cache.find(faces);
  if (it == cache.end()) it = cache.emplace(faces, irregular_sphere(faces)).first;
  return it->second;
}

const TriangleSoup& torus() {
  static const TriangleSoup soup = irregular(noisy_torus(1000, 250, 0.3, 11), 0.03, 13);
  return soup;
}

void report(benchmark::State& state, const TriangleSoup& input, std::size_t output_faces) {
  state.counters["input_faces"] = static_cast<double>(input.triangles.size());
  state.counters["output_faces"] = static_cast<double>(output_faces);
  state.counters["output_faces_per_s"] =
      benchmark::Counter(static_cast<double>(output_faces), benchmark::Counter::kIsIterationInvariantRate);
}

void convert_optimized(benchmark::State& state, const TriangleSoup& input, unsigned threads = 0) {
  if (input.triangles.empty()) {
    state.SkipWithError("input missing");
    return;
  }
  const optimized::HalfEdgeMesh base = optimized::HalfEdgeMesh::from_soup(input);
  optimized::HalfEdgeMesh mesh;
  for (auto _ : state) {
    state.PauseTiming();
    mesh = base;
    state.ResumeTiming();
    optimized::ConvertOptions options;
    options.subdivide.threads = threads;
    optimized::convert_to_567(mesh, options);
    benchmark::DoNotOptimize(mesh.live_faces());
  }
  report(state, input, mesh.live_faces());
}

void convert_reference(benchmark::State& state, const TriangleSoup& input) {
  const reference::Mesh base = reference::to_openmesh(input);
  reference::Mesh mesh;
  for (auto _ : state) {
    state.PauseTiming();
    mesh = base;
    state.ResumeTiming();
    reference::convert_to_567(mesh);
    benchmark::DoNotOptimize(mesh.n_faces());
  }
  report(state, input, reference::to_soup(mesh).triangles.size());
}

// Arguments: faces, threads (SubdivideOptions::threads; the mesh is the same for every count).
void BM_ConvertOptimized_Sphere(benchmark::State& state) {
  convert_optimized(state, sphere(static_cast<std::size_t>(state.range(0))), static_cast<unsigned>(state.range(1)));
}
void BM_ConvertReference_Sphere(benchmark::State& state) { convert_reference(state, sphere(static_cast<std::size_t>(state.range(0)))); }
void BM_ConvertOptimized_Torus(benchmark::State& state) { convert_optimized(state, torus()); }
void BM_ConvertOptimized_Cgal(benchmark::State& state, const char* name) { convert_optimized(state, cgal_mesh(name)); }
void BM_ConvertReference_Cgal(benchmark::State& state, const char* name) { convert_reference(state, cgal_mesh(name)); }

#ifdef MESH567_BENCH_PRETZEL
// The voxel pretzel of genus g (valences 4, 6 and 8 by construction), about 220K faces for g = 3.
void BM_ConvertOptimized_Pretzel(benchmark::State& state) {
  convert_optimized(state, verify::pretzel(static_cast<int>(state.range(0)), 40));
}
void BM_ConvertReference_Pretzel(benchmark::State& state) {
  convert_reference(state, verify::pretzel(static_cast<int>(state.range(0)), 40));
}
BENCHMARK(BM_ConvertOptimized_Pretzel)->DenseRange(2, 5)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ConvertReference_Pretzel)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

// CPU time counts every thread (MeasureProcessCPUTime), so that 1 and 2 threads can be read side by side.
BENCHMARK(BM_ConvertOptimized_Sphere)
    ->ArgNames({"faces", "threads"})
    ->ArgsProduct({{20000, 1000000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_ConvertReference_Sphere)->Arg(20000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ConvertOptimized_Torus)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ConvertOptimized_Cgal, bunny00, "bunny00")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ConvertReference_Cgal, bunny00, "bunny00")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ConvertOptimized_Cgal, armadillo, "armadillo")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ConvertReference_Cgal, armadillo, "armadillo")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace mesh567::bench

BENCHMARK_MAIN();
