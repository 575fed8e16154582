// Decimation of converted (5-6-7) meshes back to the face count they had before conversion: the
// optimized 5-6-7 decimation, the reference on small inputs, and two peers on the very same mesh and
// target — OpenMesh's DecimaterT with ModQuadricT and meshoptimizer's meshopt_simplify (which need not keep
// 5-6-7). Inputs: irregular spheres from ~10K to ~4.7M converted faces for the Complexity() fit and the
// goal's ~9.8M -> 1M; tori of genus 1-5 (~1M converted faces each, and a size sweep at genus 3); CGAL's
// bunny00 and armadillo, and bunny00 after two midpoint subdivisions (~10.9M -> 1.2M). OpenMesh takes
// minutes at ~10M faces, so it is left out of the 1M sphere and the subdivided bunny. OpenMesh also
// decimates the unconverted 1M-face genus-3 torus to a ninth of its faces, the peer of the command line's
// torus row (bench/run_all.py).
#include <benchmark/benchmark.h>
#include <meshoptimizer.h>

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <functional>
#include <map>
#include <string>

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

// The mesh that `make` builds, converted, with its own face count as the target; built once per
// process (`key` names it), outside every timed loop.
const Input& converted(const std::string& key, const std::function<TriangleSoup()>& make) {
  static std::map<std::string, Input> cache;
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const TriangleSoup original = make();
  Input input;
  if (!original.triangles.empty()) {
    optimized::HalfEdgeMesh mesh = optimized::HalfEdgeMesh::from_soup(original);
    optimized::convert_to_567(mesh);
    input = Input{mesh.to_soup(), original.triangles.size()};
  }
  return cache.emplace(key, std::move(input)).first->second;
}

const Input& sphere(const benchmark::State& state) {
  const auto faces = static_cast<std::size_t>(state.range(0));
  return converted("sphere " + std::to_string(faces), [&] { return irregular_sphere(faces); });
}

// Arguments: genus, faces before conversion.
const Input& torus(const benchmark::State& state) {
  const auto genus = static_cast<int>(state.range(0));
  const auto faces = static_cast<std::size_t>(state.range(1));
  return converted("torus " + std::to_string(genus) + " " + std::to_string(faces),
                   [&] { return irregular_torus(genus, faces); });
}

// The genus-3 torus of ~1M faces as a user hands it to a decimator (not converted), with a ninth of its
// faces as the target: what the command line's 1M-torus row is compared with.
const Input& raw_torus_1m() {
  static const Input input = [] {
    TriangleSoup soup = irregular_torus(3, 1000000);
    const std::size_t target = soup.triangles.size() / 9;
    return Input{std::move(soup), target};
  }();
  return input;
}

// A CGAL mesh after `levels` midpoint subdivisions.
const Input& real(const char* name, int levels) {
  return converted(std::string(name) + " " + std::to_string(levels),
                   [&] { return midpoint_subdivision(cgal_mesh(name), levels); });
}

bool missing(benchmark::State& state, const Input& input) {
  if (!input.converted.triangles.empty()) return false;
  state.SkipWithError("input missing");
  return true;
}

void report(benchmark::State& state, const Input& input, std::size_t faces_after) {
  const auto removed = static_cast<double>(input.converted.triangles.size() - faces_after);
  state.counters["input_faces"] = static_cast<double>(input.converted.triangles.size());
  state.counters["output_faces"] = static_cast<double>(faces_after);
  state.counters["removed_faces_per_s"] = benchmark::Counter(removed, benchmark::Counter::kIsIterationInvariantRate);
  state.SetComplexityN(static_cast<benchmark::IterationCount>(removed));
}

void decimate_optimized(benchmark::State& state, const Input& input) {
  if (missing(state, input)) return;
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

void decimate_reference(benchmark::State& state, const Input& input) {
  if (missing(state, input)) return;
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

void decimate_openmesh_quadric(benchmark::State& state, const Input& input) {
  if (missing(state, input)) return;
  using Mesh = reference::Mesh;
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

void simplify_meshopt(benchmark::State& state, const Input& input) {
  if (missing(state, input)) return;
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

// Spheres: one argument, the face count before conversion.
void BM_DecimateOptimized(benchmark::State& state) { decimate_optimized(state, sphere(state)); }
void BM_DecimateReference(benchmark::State& state) { decimate_reference(state, sphere(state)); }
void BM_DecimateOpenMeshQuadric(benchmark::State& state) { decimate_openmesh_quadric(state, sphere(state)); }
void BM_MeshoptSimplify(benchmark::State& state) { simplify_meshopt(state, sphere(state)); }

void BM_DecimateOptimized_Torus(benchmark::State& state) { decimate_optimized(state, torus(state)); }
void BM_DecimateReference_Torus(benchmark::State& state) { decimate_reference(state, torus(state)); }
void BM_DecimateOpenMeshQuadric_Torus(benchmark::State& state) { decimate_openmesh_quadric(state, torus(state)); }
void BM_MeshoptSimplify_Torus(benchmark::State& state) { simplify_meshopt(state, torus(state)); }

void BM_DecimateOpenMeshQuadric_RawTorus(benchmark::State& state) { decimate_openmesh_quadric(state, raw_torus_1m()); }

void BM_DecimateOptimized_Cgal(benchmark::State& state, const char* name, int levels) {
  decimate_optimized(state, real(name, levels));
}
void BM_DecimateOpenMeshQuadric_Cgal(benchmark::State& state, const char* name, int levels) {
  decimate_openmesh_quadric(state, real(name, levels));
}
void BM_MeshoptSimplify_Cgal(benchmark::State& state, const char* name, int levels) {
  simplify_meshopt(state, real(name, levels));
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

// Tori: genus 1-5 at 100K faces, and genus 3 at 10K and 300K (OpenMesh would take ~45 s there).
void tori(benchmark::internal::Benchmark* b) {
  b->ArgNames({"genus", "faces"})->ArgsProduct({{1, 2, 3, 4, 5}, {100000}})->Args({3, 10000});
}
void tori_and_300k(benchmark::internal::Benchmark* b) {
  tori(b);
  b->Args({3, 300000});
}
BENCHMARK(BM_DecimateOptimized_Torus)->Apply(tori_and_300k)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DecimateReference_Torus)->ArgNames({"genus", "faces"})->Args({3, 10000})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DecimateOpenMeshQuadric_Torus)->Apply(tori)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MeshoptSimplify_Torus)->Apply(tori_and_300k)->Unit(benchmark::kMillisecond)->UseRealTime();

// OpenMesh on the unconverted 1M-face genus-3 torus down to a ninth (~30 s), the command line's peer.
BENCHMARK(BM_DecimateOpenMeshQuadric_RawTorus)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// CGAL's meshes; the subdivided bunny without OpenMesh (~4 min).
BENCHMARK_CAPTURE(BM_DecimateOptimized_Cgal, bunny00, "bunny00", 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DecimateOpenMeshQuadric_Cgal, bunny00, "bunny00", 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_MeshoptSimplify_Cgal, bunny00, "bunny00", 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DecimateOptimized_Cgal, armadillo, "armadillo", 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DecimateOpenMeshQuadric_Cgal, armadillo, "armadillo", 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_MeshoptSimplify_Cgal, armadillo, "armadillo", 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DecimateOptimized_Cgal, bunny00_subdivided2, "bunny00", 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_MeshoptSimplify_Cgal, bunny00_subdivided2, "bunny00", 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace mesh567::bench

BENCHMARK_MAIN();
