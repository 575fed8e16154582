// parallel_levels: every index of every level is handed to exactly one range of its own level, a level
// starts only after the one before has finished everywhere, short levels stay on the calling worker, and a
// body's exception comes back after the others ran. (That the enhancement's acceptance levels decide as
// the sequential pass does is the thread tests' bitwise comparison, threads_test.cpp.)

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "optimized/parallel_levels.hpp"

namespace mesh567::optimized {
namespace {

struct Range {
  std::size_t level;
  std::size_t begin;
  std::size_t end;
  unsigned worker;
};

// The level of index k in a schedule with these boundaries.
std::size_t level_of(const std::vector<std::size_t>& level_begin, std::size_t k) {
  std::size_t l = 0;
  while (level_begin[l + 1] <= k) ++l;
  return l;
}

TEST(ParallelLevels, CoversEveryIndexOnceLevelAfterLevel) {
  // Sizes: empty levels, single indices, levels just below and above twice the minimum range, long ones.
  const std::vector<std::size_t> sizes{5, 0, 1, 63, 64, 65, 0, 1000, 3, 200, 127, 128};
  std::vector<std::size_t> level_begin{0};
  for (const std::size_t size : sizes) level_begin.push_back(level_begin.back() + size);
  const std::size_t n = level_begin.back();
  for (const unsigned threads : {1U, 2U, 3U, 8U}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    std::vector<std::atomic<int>> visits(n);
    std::vector<std::atomic<std::size_t>> done(sizes.size());
    std::atomic<bool> early{false};
    std::mutex mutex;
    std::vector<Range> ranges;
    parallel_levels(level_begin, threads, 32, [&](std::size_t begin, std::size_t end, unsigned worker) {
      const std::size_t l = level_of(level_begin, begin);
      // Every earlier level has finished: all its indices were visited.
      for (std::size_t earlier = 0; earlier < l; ++earlier) {
        if (done[earlier].load() != sizes[earlier]) early = true;
      }
      for (std::size_t k = begin; k < end; ++k) ++visits[k];
      done[l] += end - begin;
      const std::lock_guard<std::mutex> lock(mutex);
      ranges.push_back({l, begin, end, worker});
    });
    EXPECT_FALSE(early);
    for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(visits[k].load(), 1) << "index " << k;
    for (const Range& r : ranges) {
      EXPECT_LT(r.worker, thread_count(threads));
      EXPECT_LE(r.begin, r.end);
      EXPECT_GE(r.begin, level_begin[r.level]);
      EXPECT_LE(r.end, level_begin[r.level + 1]);
      // A level shorter than twice the minimum range runs on the calling worker alone.
      if (sizes[r.level] < 64) {
        EXPECT_EQ(r.worker, 0U) << "level " << r.level;
        EXPECT_EQ(r.end - r.begin, sizes[r.level]);
      }
    }
  }
}

TEST(ParallelLevels, SplitsALongLevelOverEveryWorker) {
  const std::vector<std::size_t> level_begin{0, 1000};
  std::mutex mutex;
  std::vector<unsigned> workers;
  parallel_levels(level_begin, 3, 32, [&](std::size_t, std::size_t, unsigned worker) {
    const std::lock_guard<std::mutex> lock(mutex);
    workers.push_back(worker);
  });
  std::sort(workers.begin(), workers.end());
  EXPECT_EQ(workers, (std::vector<unsigned>{0, 1, 2}));
}

TEST(ParallelLevels, RethrowsTheLowestWorkersExceptionAfterTheOthersRan) {
  const std::vector<std::size_t> level_begin{0, 300, 600};
  std::atomic<std::size_t> visited{0};
  const auto run = [&] {
    parallel_levels(level_begin, 3, 32, [&](std::size_t begin, std::size_t end, unsigned worker) {
      if (worker >= 1) throw std::runtime_error("worker " + std::to_string(worker));
      visited += end - begin;
    });
  };
  try {
    run();
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "worker 1");
  }
  // Worker 0's ranges of both levels ran: a third of each.
  EXPECT_EQ(visited.load(), 200U);
}

}  // namespace
}  // namespace mesh567::optimized
