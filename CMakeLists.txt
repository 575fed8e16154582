cmake_minimum_required(VERSION 3.25)
project(mesh567 VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MESH567_BUILD_TESTS "Build the verify/ test suite" ON)
option(MESH567_BUILD_BENCH "Build the bench/ benchmarks" ON)
option(MESH567_BUILD_FUZZERS "Build libFuzzer targets (needs clang; see the 'fuzz' preset)" OFF)
option(MESH567_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MESH567_SOAK "Run the long property-test soak instead of the default sizes" OFF)
option(MESH567_CHECKS "Check internal invariants after every mesh mutation, throwing std::logic_error (slow)" OFF)

# Both implementations must compute identical bits: no fused multiply-add contraction, no fast-math.
add_compile_options(-ffp-contract=off -fno-fast-math)

if(MESH567_CHECKS)
  add_compile_definitions(MESH567_CHECKS)
endif()

if(MESH567_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings apply to our own targets only (third-party headers are included as SYSTEM by find_package).
set(MESH567_WARNINGS -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports a false -Wrestrict on `"literal" + std::string` at -O2 (GCC bug 105651).
  list(APPEND MESH567_WARNINGS -Wno-restrict)
endif()

find_package(OpenMesh REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(reference)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/optimized/CMakeLists.txt)
  add_subdirectory(optimized)
endif()
add_subdirectory(app)
add_subdirectory(mesh567)

if(MESH567_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  enable_testing()
  add_subdirectory(verify)
endif()

# After the tests: the bindings register their pytest run with ctest. A sanitized module could not be
# loaded into an uninstrumented interpreter, so sanitized builds leave it out.
option(MESH567_BUILD_PYTHON "Build the Python bindings (pybind11)" ON)
if(MESH567_BUILD_PYTHON AND NOT MESH567_SANITIZE)
  add_subdirectory(python)
endif()

add_subdirectory(fuzz)

if(MESH567_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
