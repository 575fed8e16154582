#pragma once
//! The precondition every metric checks once at its entry.

#include <string_view>

#include "core/triangle_soup.hpp"

namespace mesh567::metrics {

//! Throws std::invalid_argument, naming `caller` and the first offending element, unless the soup has at
//! least one and fewer than 2^32 triangles, every index below positions.size(), and finite positions at
//! every referenced vertex. O(F).
void require_measurable(const TriangleSoup& soup, std::string_view caller);

}  // namespace mesh567::metrics
