// Conversion to 5-6-7 (low-valence removal, 1-to-9 subdivision, high-valence removal) on irregular
// geodesic spheres, noisy tori of genus 1-5, CGAL meshes and bunny00 after two midpoint subdivisions: the
// optimized implementation at every size, the reference beside it on the small inputs. Counter
// output_faces_per_s is the goal's unit.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "bench/inputs.hpp"
#include "optimized/convert.hpp"
#include "reference/convert.hpp"

namespace mesh567::bench {
namespace {

const TriangleSoup& sphere(std::size_t faces) {
  static std::map<std::size_t, TriangleSoup> cache;
  auto it = cache.find(faces);
  if (it == cache.end()) it = cache.emplace(faces, irregular_sphere(faces)).first;
  return it->second;
}

// Arguments: genus, faces.
const TriangleSoup& torus(const benchmark::State& state) {
  static std::map<std::pair<std::int64_t, std::int64_t>, TriangleSoup> cache;
  const std::pair key{state.range(0), state.range(1)};
  auto it = cache.find(key);
  if (it == cache.end()) {
    it = cache.emplace(key, irregular_torus(static_cast<int>(key.first), static_cast<std::size_t>(key.second))).first;
  }
  return it->second;
}

// A CGAL mesh after `levels` midpoint subdivisions.
const TriangleSoup& real(const char* name, int levels) {
  static std::map<std::pair<std::string, int>, TriangleSoup> cache;
  const std::pair<std::string, int> key{name, levels};
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, midpoint_subdivision(cgal_mesh(name), levels)).first;
  return it->second;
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
  if (input.triangles.empty()) {
    state.SkipWithError("input missing");
    return;
  }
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
void BM_ConvertOptimized_Torus(benchmark::State& state) { convert_optimized(state, torus(state)); }
void BM_ConvertReference_Torus(benchmark::State& state) { convert_reference(state, torus(state)); }
void BM_ConvertOptimized_Cgal(benchmark::State& state, const char* name, int levels) {
  convert_optimized(state, real(name, levels));
}
void BM_ConvertReference_Cgal(benchmark::State& state, const char* name, int levels) {
  convert_reference(state, real(name, levels));
}

// CPU time counts every thread (MeasureProcessCPUTime), so that 1 and 2 threads can be read side by side.
BENCHMARK(BM_ConvertOptimized_Sphere)
    ->ArgNames({"faces", "threads"})
    ->ArgsProduct({{20000, 1000000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_ConvertReference_Sphere)->Arg(20000)->Unit(benchmark::kMillisecond)->UseRealTime();
// Tori of genus 1-5 at 100K faces, and genus 3 at 1M.
BENCHMARK(BM_ConvertOptimized_Torus)
    ->ArgNames({"genus", "faces"})
    ->ArgsProduct({{1, 2, 3, 4, 5}, {100000}})
    ->Args({3, 1000000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_ConvertReference_Torus)
    ->ArgNames({"genus", "faces"})
    ->ArgsProduct({{1, 2, 3, 4, 5}, {100000}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ConvertOptimized_Cgal, bunny00, "bunny00", 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ConvertReference_Cgal, bunny00, "bunny00", 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ConvertOptimized_Cgal, armadillo, "armadillo", 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ConvertReference_Cgal, armadillo, "armadillo", 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ConvertOptimized_Cgal, bunny00_subdivided2, "bunny00", 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace mesh567::bench

BENCHMARK_MAIN();
