// The whole pipeline (conversion, decimation to the input's face count, enhancement) on irregular
// geodesic spheres, noisy tori of genus 1-5, CGAL meshes and bunny00 after two midpoint subdivisions;
// the reference beside it on the small inputs.
// peak_rss_mb is the process's peak resident set after the run (getrusage), so run one benchmark per
// process (--benchmark_filter) to read it for that benchmark alone.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <map>

#include "bench/inputs.hpp"
#include "optimized/remesh.hpp"
#include "reference/remesh.hpp"

namespace mesh567::bench {
namespace {

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// A function pointer, so that naming remesh picks its soup overload.
using Remesh = RemeshResult (*)(const TriangleSoup&, const RemeshOptions&);

void run(benchmark::State& state, const TriangleSoup& input, Remesh remesh, unsigned threads = 0) {
  if (input.triangles.empty()) {
    state.SkipWithError("input missing");
    return;
  }
  RemeshOptions options;
  options.threads = threads;
  RemeshResult result;
  for (auto _ : state) {
    result = remesh(input, options);
    benchmark::DoNotOptimize(result.mesh.triangles.data());
  }
  state.counters["input_faces"] = static_cast<double>(input.triangles.size());
  state.counters["output_faces"] = static_cast<double>(result.mesh.triangles.size());
  for (const StageReport& stage : result.stages) state.counters[stage.name + "_s"] = stage.seconds;
  state.counters["peak_rss_mb"] = peak_rss_mb();
  state.SetLabel(result.stop_reason);
}

const TriangleSoup& sphere(std::size_t faces) {
  static std::map<std::size_t, TriangleSoup> cache;
  auto it = cache.find(faces);
  if (it == cache.end()) it = cache.emplace(faces, irregular_sphere(faces)).first;
  return it->second;
}

// Arguments: faces, threads (RemeshOptions::threads; the output is the same for every count).
void BM_PipelineOptimized_Sphere(benchmark::State& state) {
  run(state, sphere(static_cast<std::size_t>(state.range(0))), optimized::remesh,
      static_cast<unsigned>(state.range(1)));
}
void BM_PipelineReference_Sphere(benchmark::State& state) {
  run(state, sphere(static_cast<std::size_t>(state.range(0))), reference::remesh);
}
// Arguments: genus, faces.
void BM_PipelineOptimized_Torus(benchmark::State& state) {
  run(state, irregular_torus(static_cast<int>(state.range(0)), static_cast<std::size_t>(state.range(1))), optimized::remesh);
}
void BM_PipelineReference_Torus(benchmark::State& state) {
  run(state, irregular_torus(static_cast<int>(state.range(0)), static_cast<std::size_t>(state.range(1))), reference::remesh);
}
// A CGAL mesh after `levels` midpoint subdivisions.
void BM_PipelineOptimized_Cgal(benchmark::State& state, const char* name, int levels) {
  run(state, midpoint_subdivision(cgal_mesh(name), levels), optimized::remesh);
}
void BM_PipelineReference_Cgal(benchmark::State& state, const char* name, int levels) {
  run(state, midpoint_subdivision(cgal_mesh(name), levels), reference::remesh);
}

// CPU time counts every thread (MeasureProcessCPUTime), so that 1 and 2 threads can be read side by side.
BENCHMARK(BM_PipelineOptimized_Sphere)
    ->ArgNames({"faces", "threads"})
    ->ArgsProduct({{5000, 1000000}, {1, 2}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_PipelineReference_Sphere)->Arg(5000)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PipelineOptimized_Torus)
    ->ArgNames({"genus", "faces"})
    ->ArgsProduct({{1, 2, 3, 4, 5}, {100000}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PipelineReference_Torus)->ArgNames({"genus", "faces"})->Args({3, 10000})->Iterations(1)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PipelineOptimized_Cgal, bunny00, "bunny00", 0)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PipelineOptimized_Cgal, armadillo, "armadillo", 0)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PipelineReference_Cgal, armadillo, "armadillo", 0)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PipelineOptimized_Cgal, bunny00_subdivided2, "bunny00", 2)->Iterations(1)
    ->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace mesh567::bench

BENCHMARK_MAIN();
