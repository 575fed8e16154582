# libFuzzer targets for the mesh readers, and a plain replay runner per target that ctest uses (with any
# compiler) to run the seed corpus and every saved regression. Sanitizer and fuzzer flags come from here
# and the "fuzz" preset, never from the sources.
set(MESH567_FUZZ_TARGETS fuzz_read_obj fuzz_read_off fuzz_read_ply fuzz_read_stl)

if(MESH567_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MESH567_BUILD_FUZZERS needs clang (libFuzzer); use the 'fuzz' preset")
  endif()
  # A copy of the core library with coverage instrumentation, so that libFuzzer is guided by the readers'
  # branches and not only by the target's few lines.
  get_target_property(MESH567_CORE_SOURCES mesh567_core SOURCES)
  get_target_property(MESH567_CORE_LIBRARIES mesh567_core LINK_LIBRARIES)
  add_library(mesh567_core_fuzz STATIC ${MESH567_CORE_SOURCES})
  target_include_directories(mesh567_core_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mesh567_core_fuzz PUBLIC ${MESH567_CORE_LIBRARIES})
  target_compile_options(mesh567_core_fuzz PRIVATE -fsanitize=fuzzer-no-link)
endif()

foreach(target IN LISTS MESH567_FUZZ_TARGETS)
  if(MESH567_BUILD_FUZZERS)
    add_executable(${target} ${target}.cc)
    target_compile_options(${target} PRIVATE ${MESH567_WARNINGS} -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${target} PRIVATE mesh567_core_fuzz)
  endif()

  add_executable(${target}_replay ${target}.cc replay_main.cc)
  target_compile_options(${target}_replay PRIVATE ${MESH567_WARNINGS})
  target_link_libraries(${target}_replay PRIVATE mesh567_core)
  add_test(NAME ${target}_replay
           COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
endforeach()
