// The huge-page advice covers exactly the whole 2 MiB pages inside a block (optimized/
// uninitialized_allocator.hpp): never memory before or after it, and nothing for a block that spans no
// whole page. Results never depend on the advice, so only this arithmetic can show it wrong.
#include <gtest/gtest.h>

#include <cstdint>

#include "optimized/uninitialized_allocator.hpp"

namespace mesh567::optimized {
namespace {

constexpr std::uintptr_t kPage = std::uintptr_t{1} << 21U;

TEST(OptimizedUninitializedAllocator, HugePagesOfAnAlignedBlockAreTheBlock) {
  const HugePageSpan span = huge_pages_inside(5 * kPage, 3 * kPage);
  EXPECT_EQ(span.begin, 5 * kPage);
  EXPECT_EQ(span.end, 8 * kPage);
}

TEST(OptimizedUninitializedAllocator, HugePagesStayInsideAnUnalignedBlock) {
  // The block runs from a bit past page 5 to a bit past page 9: pages 6, 7 and 8 are whole inside it.
  const std::uintptr_t start = 5 * kPage + 4096;
  const HugePageSpan span = huge_pages_inside(start, 4 * kPage + 100);
  EXPECT_EQ(span.begin, 6 * kPage);
  EXPECT_EQ(span.end, 9 * kPage);
  EXPECT_GE(span.begin, start);
  EXPECT_LE(span.end, start + 4 * kPage + 100);
}

TEST(OptimizedUninitializedAllocator, ABlockWithinOnePageSpansNoHugePage) {
  const HugePageSpan span = huge_pages_inside(3 * kPage + 64, kPage - 128);
  EXPECT_LE(span.end, span.begin);
}

TEST(OptimizedUninitializedAllocator, ABlockCrossingOneBoundarySpansNoWholeHugePage) {
  const HugePageSpan span = huge_pages_inside(3 * kPage + 4096, kPage);
  EXPECT_LE(span.end, span.begin);
}

}  // namespace
}  // namespace mesh567::optimized
