#pragma once
//! Counts and measures of a soup, for the `stats` command and the tests: sizes, topology per connected
//! component, the valence distribution, and exact-formula geometry.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/triangle_soup.hpp"

namespace mesh567 {

struct MeshStats {
  std::size_t vertices = 0;  //!< every position, referenced or not
  std::size_t edges = 0;     //!< distinct undirected edges of well-formed faces
  std::size_t faces = 0;     //!< every face
  std::size_t components = 0;  //!< connected through shared vertices; unreferenced vertices are no component
  //! Referenced vertices − edges + well-formed faces.
  long euler_characteristic = 0;
  //! Sum of genus_per_component; like it, meaningful only when `valid`.
  long genus = 0;
  //! (2 − χ)/2 of each component, components in order of their smallest face index.
  std::vector<long> genus_per_component;
  //! Number of distinct neighbours -> how many referenced vertices have it.
  std::map<int, std::size_t> valence;
  int min_valence = 0;  //!< 0 when no vertex is referenced
  int max_valence = 0;
  //! Share of referenced vertices with valence 5, 6 or 7 (0 when none is referenced).
  double share_567 = 0.0;
  double bbox_diagonal = 0.0;  //!< of the finite referenced positions
  double area = 0.0;
  //! Signed, by the divergence theorem (Σ a·(b×c)/6): positive for outward faces of a closed mesh.
  double volume = 0.0;
  bool valid = false;  //!< validate(soup).valid
  std::vector<std::string> problems;  //!< validate(soup).problems
};

//! Works on any soup: faces with an out-of-range or repeated index ("malformed") count in `faces` but are
//! left out of everything else; a vertex is "referenced" when a well-formed face uses it; faces with a
//! non-finite corner are left out of area and volume. O(V log V + F log F).
MeshStats compute_stats(const TriangleSoup& soup);

//! Keys: vertices edges faces components euler_characteristic genus genus_per_component valence (an
//! object whose keys are the valences as decimal strings) min_valence max_valence share_567 bbox_diagonal
//! area volume valid problems.
nlohmann::json to_json(const MeshStats& stats);

//! A short, aligned, human-readable table, one quantity per line, ending in a newline.
std::string to_text(const MeshStats& stats);

}  // namespace mesh567
