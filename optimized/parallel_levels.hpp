#pragma once
//! Level-synchronous fork-join, for a sequential pass whose steps depend on a few earlier steps only: once
//! the steps are grouped into levels such that every step depends on steps of lower levels alone, running
//! the levels in order, each level's steps concurrently, gives what the sequential pass gives.

#include <barrier>
#include <cstddef>
#include <exception>
#include <latch>
#include <optional>
#include <span>
#include <system_error>
#include <thread>
#include <vector>

#include "optimized/parallel_for.hpp"

namespace mesh567::optimized {

//! Calls body(begin, end, worker) over [level_begin[l], level_begin[l + 1]) for l = 0, 1, ... in order,
//! each level split into contiguous ranges over the workers (worker 0 the calling thread; a level shorter
//! than twice `min_range` on worker 0 alone), and starts a level only when every range of the level
//! before has returned; nothing is called for an empty level. `worker` < thread_count(threads) tells a
//! body which per-worker scratch space and tallies are its own. When a body throws, the other workers'
//! ranges still run (the thrower's later ones are skipped) and the exception of the lowest worker that
//! threw is rethrown; when the system refuses to start a thread, fewer workers share the levels.
template <typename Body>
void parallel_levels(std::span<const std::size_t> level_begin, unsigned threads, std::size_t min_range,
                     const Body& body) {
  if (level_begin.size() < 2) return;
  const std::size_t levels = level_begin.size() - 1;
  const unsigned wanted = thread_count(threads);
  if (wanted == 1) {
    for (std::size_t l = 0; l < levels; ++l) {
      if (level_begin[l] < level_begin[l + 1]) body(level_begin[l], level_begin[l + 1], 0U);
    }
    return;
  }
  std::vector<std::exception_ptr> errors(wanted);
  unsigned workers = 1;  // final before `go` opens: the threads read it only after that
  std::latch go(1);
  // Made for `workers` before `go` opens, and destroyed after every thread has been joined: a thread may
  // still be inside its last arrive_and_wait when the calling thread leaves its own.
  std::optional<std::barrier<>> sync;
  const auto run = [&](unsigned worker) {
    for (std::size_t l = 0; l < levels; ++l) {
      const std::size_t begin = level_begin[l];
      const std::size_t size = level_begin[l + 1] - begin;
      if (size == 0) continue;  // every worker skips it, so no one waits for it
      const std::size_t parts = size < 2 * min_range ? 1 : workers;
      if (worker < parts && !errors[worker]) {
        try {
          body(begin + (size / parts) * worker + std::min<std::size_t>(worker, size % parts),
               begin + (size / parts) * (worker + 1) + std::min<std::size_t>(worker + 1, size % parts), worker);
        } catch (...) {
          errors[worker] = std::current_exception();
        }
      }
      sync->arrive_and_wait();
    }
  };
  {
    std::vector<std::jthread> pool;  // joined when the block ends, whatever happens inside it
    pool.reserve(wanted - 1);
    try {
      for (unsigned worker = 1; worker < wanted; ++worker) {
        pool.emplace_back([&, worker] {
          go.wait();
          run(worker);
        });
        ++workers;
      }
    } catch (const std::system_error&) {
      // Out of threads: the workers started so far share the levels.
    }
    sync.emplace(static_cast<std::ptrdiff_t>(workers));
    go.count_down();
    run(0);
  }
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace mesh567::optimized
