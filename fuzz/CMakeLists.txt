# libFuzzer targets for the mesh readers, the reference pipeline and the two pipelines against each other,
# and a plain replay runner per target that ctest uses (with any compiler) to run the seed corpus and every
# saved regression. Sanitizer and fuzzer flags come from here and the "fuzz" preset, never from the sources.
set(MESH567_FUZZ_READER_TARGETS fuzz_read_obj fuzz_read_off fuzz_read_ply fuzz_read_stl)
set(MESH567_FUZZ_PIPELINE_TARGETS fuzz_remesh)
# The optimized library is optional at the top level, and so is the target that compares it.
if(TARGET mesh567_optimized)
  set(MESH567_FUZZ_DIFFERENTIAL_TARGETS fuzz_differential)
endif()

if(MESH567_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MESH567_BUILD_FUZZERS needs clang (libFuzzer); use the 'fuzz' preset")
  endif()
  # Copies of the libraries with coverage instrumentation, so that libFuzzer is guided by the readers' and
  # the pipelines' branches and not only by the target's few lines.
  get_target_property(MESH567_CORE_SOURCES mesh567_core SOURCES)
  get_target_property(MESH567_CORE_LIBRARIES mesh567_core LINK_LIBRARIES)
  add_library(mesh567_core_fuzz STATIC ${MESH567_CORE_SOURCES})
  target_include_directories(mesh567_core_fuzz PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  target_link_libraries(mesh567_core_fuzz PUBLIC ${MESH567_CORE_LIBRARIES})
  target_compile_options(mesh567_core_fuzz PRIVATE -fsanitize=fuzzer-no-link)

  get_target_property(MESH567_REFERENCE_SOURCES mesh567_reference SOURCES)
  add_library(mesh567_reference_fuzz STATIC ${MESH567_REFERENCE_SOURCES})
  target_include_directories(mesh567_reference_fuzz PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  target_link_libraries(mesh567_reference_fuzz PUBLIC mesh567_core_fuzz OpenMeshCore)
  target_compile_options(mesh567_reference_fuzz PRIVATE -fsanitize=fuzzer-no-link)

  if(TARGET mesh567_optimized)
    get_target_property(MESH567_OPTIMIZED_SOURCES mesh567_optimized SOURCES)
    add_library(mesh567_optimized_fuzz STATIC ${MESH567_OPTIMIZED_SOURCES})
    target_include_directories(mesh567_optimized_fuzz PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
    target_link_libraries(mesh567_optimized_fuzz PUBLIC mesh567_core_fuzz)
    target_compile_options(mesh567_optimized_fuzz PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endif()

foreach(target IN LISTS MESH567_FUZZ_READER_TARGETS MESH567_FUZZ_PIPELINE_TARGETS MESH567_FUZZ_DIFFERENTIAL_TARGETS)
  if(target IN_LIST MESH567_FUZZ_DIFFERENTIAL_TARGETS)
    set(libraries mesh567_reference mesh567_optimized)
  elseif(target IN_LIST MESH567_FUZZ_PIPELINE_TARGETS)
    set(libraries mesh567_reference)
  else()
    set(libraries mesh567_core)
  endif()
  # The pipeline target checks "on the input surface" with the tests' brute force, not the library's BVH.
  set(extra_sources)
  if(target STREQUAL "fuzz_remesh")
    set(extra_sources ${PROJECT_SOURCE_DIR}/verify/support/surface_distance.cpp)
  endif()

  if(MESH567_BUILD_FUZZERS)
    list(TRANSFORM libraries APPEND _fuzz OUTPUT_VARIABLE fuzz_libraries)
    add_executable(${target} ${target}.cc)
    target_compile_options(${target} PRIVATE ${MESH567_WARNINGS} -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${target} PRIVATE ${fuzz_libraries})
    target_sources(${target} PRIVATE ${extra_sources})
  endif()

  add_executable(${target}_replay ${target}.cc replay_main.cc ${extra_sources})
  target_compile_options(${target}_replay PRIVATE ${MESH567_WARNINGS})
  target_link_libraries(${target}_replay PRIVATE ${libraries})
  add_test(NAME ${target}_replay
           COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
endforeach()
