#pragma once
//! The optimized pipeline's internal checks. A broken precondition of a mesh mutation, or a mesh broken
//! by one, is a bug in the caller: builds with MESH567_CHECKS (the CMake option of that name, on in the
//! debug, asan and fuzz presets, so that the whole suite and every fuzz campaign run them) throw
//! std::logic_error, which tests and fuzzers see, unlike abort; other builds compile the checks away.

#include <stdexcept>
#include <string>

namespace mesh567::optimized {

#ifdef MESH567_CHECKS
inline constexpr bool kChecks = true;
#define MESH567_OPT_ASSERT(condition, message)                                              \
  do {                                                                                      \
    if (!(condition)) throw std::logic_error(std::string("optimized: ") + (message));       \
  } while (false)
#else
inline constexpr bool kChecks = false;
#define MESH567_OPT_ASSERT(condition, message) static_cast<void>(0)
#endif

}  // namespace mesh567::optimized
