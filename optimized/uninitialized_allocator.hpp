#pragma once
//! An allocator for the optimized mesh's large flat arrays. Its value-less construct() default-initializes,
//! so that resizing a vector of indices does not first fill hundreds of megabytes with zeros that the
//! caller overwrites right away (the 1-to-9 subdivision writes every entry of its new arrays exactly once).
//! And it asks for huge pages for large blocks (advise_huge_pages).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mesh567::optimized {

//! Blocks at least this large are worth huge pages: they span whole 2 MiB pages.
inline constexpr std::size_t kHugePageWorthyBytes = std::size_t{4} << 20U;

//! The whole 2 MiB pages inside the block [start, start + bytes), as addresses [begin, end); empty
//! (end <= begin) when the block spans none. Advice beyond the block would reach memory it does not own.
struct HugePageSpan {
  std::uintptr_t begin;
  std::uintptr_t end;
};
inline HugePageSpan huge_pages_inside(std::uintptr_t start, std::size_t bytes) {
  constexpr std::uintptr_t kHugePage = std::uintptr_t{1} << 21U;
  return {(start + kHugePage - 1) & ~(kHugePage - 1), (start + bytes) & ~(kHugePage - 1)};
}

//! Asks the kernel (Linux transparent huge pages, "madvise" mode) to back the whole 2 MiB pages inside
//! [data, data + bytes) with huge pages, before they are first touched. Touching fresh memory costs one
//! page fault per page, and a page fault costs far more than writing 4 KiB (a lot more again under
//! virtualization): the subdivision's 500 MB of new arrays spent most of their time in the kernel. Only
//! advice: the contents and every result are the same with or without it, and where it is refused or
//! unsupported nothing changes.
inline void advise_huge_pages([[maybe_unused]] const void* data, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < kHugePageWorthyBytes) return;
  const HugePageSpan span = huge_pages_inside(reinterpret_cast<std::uintptr_t>(data), bytes);
  if (span.end > span.begin) {
    madvise(reinterpret_cast<void*>(span.begin), span.end - span.begin, MADV_HUGEPAGE);  // NOLINT: advice only
  }
#endif
}

//! v.reserve(capacity), with huge pages for the block when it is new: for a std::vector, whose allocator
//! cannot ask for them itself, and before anything is written to it.
template <typename Vector>
void reserve_huge(Vector& v, std::size_t capacity) {
  if (capacity <= v.capacity()) return;
  v.reserve(capacity);
  advise_huge_pages(v.data() + v.size(), (v.capacity() - v.size()) * sizeof(typename Vector::value_type));
}

template <typename T>
class UninitializedAllocator : public std::allocator<T> {
 public:
  template <typename U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <typename U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}  // NOLINT: implicit like std::allocator

  T* allocate(std::size_t n) {
    T* block = std::allocator<T>::allocate(n);
    advise_huge_pages(block, n * sizeof(T));
    return block;
  }

  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

//! A vector whose resize(n) leaves new trivially constructible elements uninitialized and whose large
//! blocks get huge pages.
template <typename T>
using UninitializedVector = std::vector<T, UninitializedAllocator<T>>;

}  // namespace mesh567::optimized
