# Google Benchmark programs: the optimized pipeline against its peers (the reference, OpenMesh's
# DecimaterT with ModQuadricT, meshoptimizer's meshopt_simplify) on the same inputs in the same run.
# Run with --benchmark_out=FILE.json --benchmark_out_format=json; see bench/README.md.
find_package(meshoptimizer REQUIRED)

set(MESH567_BENCH_MESH_DIR "${PROJECT_SOURCE_DIR}/.cache/cgal-meshes" CACHE PATH "CGAL meshes for the benchmarks")

add_library(mesh567_bench_inputs STATIC inputs.cpp)
target_include_directories(mesh567_bench_inputs PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(mesh567_bench_inputs PRIVATE ${MESH567_WARNINGS})
target_compile_definitions(mesh567_bench_inputs PRIVATE MESH567_BENCH_MESH_DIR="${MESH567_BENCH_MESH_DIR}")
target_link_libraries(mesh567_bench_inputs PUBLIC mesh567_optimized mesh567_core)

foreach(name conversion_bench decimation_bench pipeline_bench)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${MESH567_WARNINGS})
  target_link_libraries(${name} PRIVATE mesh567_bench_inputs mesh567_optimized mesh567_reference OpenMeshCore
                                        OpenMeshTools meshoptimizer::meshoptimizer benchmark::benchmark)
endforeach()

add_executable(write_input write_input.cpp)
target_compile_options(write_input PRIVATE ${MESH567_WARNINGS})
target_link_libraries(write_input PRIVATE mesh567_bench_inputs mesh567_core)


# CGAL as a peer and independent measurer for bench/fidelity.py. Compiling CGAL takes a minute, so the
# target is built only on request (`--target cgal_peer`); without libcgal-dev (.ci/install-bench-deps)
# it does not exist and fidelity.py leaves CGAL's columns out.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(cgal_peer EXCLUDE_FROM_ALL cgal_peer.cpp)
  target_compile_options(cgal_peer PRIVATE ${MESH567_WARNINGS})
  target_link_libraries(cgal_peer PRIVATE CGAL::CGAL)
endif()
