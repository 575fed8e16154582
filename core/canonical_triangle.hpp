#pragma once
//! The canonical and sorted forms of a face's vertex triple (ALGORITHM.md §0.1, §0.3): every formula of
//! the numeric kernel takes a face's corners in canonical order, and every face order is by sorted triple.

#include <algorithm>

#include "core/triangle_soup.hpp"

namespace mesh567 {

//! t rotated so that its smallest index comes first, orientation kept (the first of equal indices wins).
inline Triangle canonical(Triangle t) {
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

//! t's indices in ascending order (orientation lost): the key faces are ordered by.
inline Triangle sorted(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace mesh567
