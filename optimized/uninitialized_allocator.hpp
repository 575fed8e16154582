#pragma once
//! An allocator whose value-less construct() default-initializes, so that resizing a vector of indices
//! does not first fill hundreds of megabytes with zeros that the caller overwrites right away (the
//! 1-to-9 subdivision writes every entry of its new arrays exactly once).

#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace mesh567::optimized {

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

  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

//! A vector whose resize(n) leaves new trivially constructible elements uninitialized.
template <typename T>
using UninitializedVector = std::vector<T, UninitializedAllocator<T>>;

}  // namespace mesh567::optimized
