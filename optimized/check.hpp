#pragma once
//! The optimized pipeline's internal-invariant assertion: a broken precondition of a mesh mutation is a
//! bug in the caller, so builds without NDEBUG throw std::logic_error (tests can catch it, unlike
//! abort), and Release builds compile the check away.

#include <stdexcept>
#include <string>

#ifdef NDEBUG
#define MESH567_OPT_ASSERT(condition, message) static_cast<void>(0)
#else
#define MESH567_OPT_ASSERT(condition, message)                                              \
  do {                                                                                      \
    if (!(condition)) throw std::logic_error(std::string("optimized: ") + (message));       \
  } while (false)
#endif
