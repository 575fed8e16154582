#pragma once
//! The canonical and sorted forms of a face's vertex triple (ALGORITHM.md §0.1, §0.3): every formula of
//! the numeric kernel takes a face's corners in canonical order, and every face order is by sorted triple.

#include <algorithm>
#include <array>

#include "core/triangle_soup.hpp"

namespace mesh567 {

//! t rotated so that its smallest element comes first, orientation kept (the first of equal elements
//! wins): vertex indices, or any handle ordered by its index. Only operator< is used.
template <class T>
constexpr std::array<T, 3> canonical(const std::array<T, 3>& t) {
  if (!(t[1] < t[0]) && !(t[2] < t[0])) return t;
  if (!(t[2] < t[1])) return {t[1], t[2], t[0]};
  return {t[2], t[0], t[1]};
}

//! t's indices in ascending order (orientation lost): the key faces are ordered by.
inline Triangle sorted(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace mesh567
