#pragma once
//! Fork-join over contiguous index ranges, for the steps of the optimized phases that are embarrassingly
//! parallel: every index's result is a function of data no other index writes, so how [0, n) is split
//! (and over how many threads) never changes a result, only how long it takes.

#include <algorithm>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace mesh567::optimized {

//! The number of threads a `threads` option asks for: itself, or all cores
//! (std::thread::hardware_concurrency(), at least 1) when it is 0.
inline unsigned thread_count(unsigned threads) {
  return threads > 0 ? threads : std::max(1U, std::thread::hardware_concurrency());
}

//! Splits [0, n) into k contiguous ranges of nearly equal length, k = min(thread_count(threads),
//! ceil(n / min_range)) (at least 1), and calls body(begin, end) once per range: the first range on the
//! calling thread, the others on threads of their own; returns when all have finished. Ranges are in
//! ascending order and cover [0, n) exactly once. A body must write only what belongs to its own range
//! (per-range scratch space lives inside the body). When a body throws, the other ranges still run to
//! the end and the exception of the lowest range that threw is rethrown. When the system refuses to
//! start a thread, the remaining ranges run on the calling thread. Nothing is called when n == 0.
template <typename Body>
void parallel_for(std::size_t n, unsigned threads, std::size_t min_range, const Body& body) {
  if (n == 0) return;
  const std::size_t most = min_range > 1 ? (n + min_range - 1) / min_range : n;
  const std::size_t ranges = std::max<std::size_t>(1, std::min<std::size_t>(thread_count(threads), most));
  if (ranges == 1) {
    body(std::size_t{0}, n);
    return;
  }
  const auto begin = [&](std::size_t k) { return (n / ranges) * k + std::min(k, n % ranges); };
  std::vector<std::exception_ptr> errors(ranges);
  const auto run = [&](std::size_t k) {
    try {
      body(begin(k), begin(k + 1));
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  std::size_t started = 1;
  {
    std::vector<std::jthread> pool;  // joined when the block ends, whatever happens inside it
    pool.reserve(ranges - 1);
    try {
      for (; started < ranges; ++started) pool.emplace_back(run, started);
    } catch (const std::system_error&) {
      // Out of threads: the ranges not started yet run here instead.
    }
    run(0);
    for (std::size_t k = started; k < ranges; ++k) run(k);
  }
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace mesh567::optimized
