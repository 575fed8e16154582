#pragma once
//! One closed mesh from a family, a genus, a size and a seed: the property tests' generators for people
//! testing their own remeshers (`mesh567 generate`). Valid by construction, the same for the same options.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "core/triangle_soup.hpp"

namespace mesh567::generate {

enum class Family { random, tetrahedron, octahedron, icosahedron, bipyramid, low_cluster, high_cluster, components };

//! The command-line name of a family: random, tetrahedron, …, low-cluster, high-cluster, components.
const char* family_name(Family family);

struct GenerateOptions {
  Family family = Family::random;
  //! Genus of the mesh (random, low-cluster, high-cluster) or the largest genus of a component (components).
  //! Ignored by the solids and the bipyramid (genus 0).
  int genus = 0;
  //! About this many faces: the base surface's resolution nearest to it, before the edits (which change
  //! the count a little). Ignored by the solids; a bipyramid has faces/2 (at least 3) apex valence.
  std::size_t faces = 1000;
  std::uint64_t seed = 0;
};

//! The mesh. random: a base surface of the genus (ellipsoid, torus, pretzel) with random legal edits
//! (at most 400: each costs O(F)) and shuffled vertex and face order; low-cluster / high-cluster: the same
//! base with a cluster of valence-3/4 vertices / a few high-valence vertices close together; components:
//! two or three random meshes side by side, each of genus at most `genus`. Throws std::invalid_argument
//! for a negative genus or zero faces. Time O(edits · F), a few seconds at a million faces.
TriangleSoup generate_mesh(const GenerateOptions& options);

}  // namespace mesh567::generate
