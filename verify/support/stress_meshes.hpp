#pragma once
//! The hand-picked closed meshes every phase's fixed-mesh tests run on, named for failure messages: the
//! Platonic solids with low valences, an ellipsoid, a torus, a genus-3 pretzel, and bipyramids whose
//! apex valence runs from 3 to 200 (the high-valence cases of the theorem).

#include <string>
#include <utility>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::verify {

std::vector<std::pair<std::string, TriangleSoup>> stress_meshes();

}  // namespace mesh567::verify
