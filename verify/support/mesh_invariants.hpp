#pragma once
//! What the reference phase tests check on every output, counted straight from the soup with ordered sets
//! (independent of compute_stats()): one-rings, the valence histogram, the Euler characteristic, and the
//! validity-and-topology check that opens every phase contract. Plus the scaffolding those tests share:
//! the soak size switch, the share of cases a property printed, and the "run one phase on a soup" wrapper.

#include <cstddef>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "core/triangle_soup.hpp"
#include "reference/openmesh_mesh.hpp"

namespace mesh567::verify {

//! Property sizes: the given size by default (the whole suite runs in seconds), the generators' maximum
//! (100) when soaking. MESH567_SOAK is a definition of the test targets, not of this library, so the switch
//! has internal linkage: each test sees its own build's value and no two definitions can collide.
#ifdef MESH567_SOAK
static constexpr int property_size(int) { return 100; }
#else
static constexpr int property_size(int n) { return n; }
#endif

//! 100 * part / whole, the share in percent that the properties print and bound (how often a case reached
//! what they classify). Precondition: whole > 0.
inline double percent(std::size_t part, std::size_t whole) {
  return 100.0 * static_cast<double>(part) / static_cast<double>(whole);
}

//! For every position (referenced or not) the set of vertices that follow it in some face (t[k] ->
//! t[k+1]); on a closed oriented manifold that is its one-ring, and its size the valence. Precondition:
//! every face index is in range. O(F log F).
std::vector<std::set<VertexIndex>> one_rings(const TriangleSoup& soup);

//! counts[k] = how many positions have a one_rings() set of size k, for k = 0..7; counts[8] collects every
//! size above 7. Unreferenced positions count as valence 0. Same precondition and cost as one_rings().
std::vector<std::size_t> valence_counts(const TriangleSoup& soup);

//! Positions (referenced or not) whose one_rings() size is not 5, 6 or 7; 0 exactly for a 5-6-7 mesh
//! without unreferenced vertices. Same precondition and cost as one_rings().
std::size_t valence_count_outside_567(const TriangleSoup& soup);

//! Every position (referenced or not) − distinct undirected edges + faces. Precondition: none (indices are
//! only compared). O(F log F).
long euler_characteristic(const TriangleSoup& soup);

//! The first two promises every phase keeps, as the phase tests word them: "invalid output: <validate()'s
//! first problem>" when validate(output) rejects `output`, else "Euler characteristic changed" when
//! euler_characteristic() differs from the input's, else the empty string. O(F log F).
std::string validity_or_euler_violation(const TriangleSoup& input, const TriangleSoup& output);

//! The soup a reference phase left behind and what the phase reported.
template <class Result>
struct PhaseRun {
  TriangleSoup output;
  Result result;
};

//! Loads `input` into OpenMesh, calls `phase(mesh)` and returns the mesh converted back together with the
//! phase's result. Throws whatever reference::to_openmesh() or the phase throws.
template <class Phase>
auto run_phase(const TriangleSoup& input, Phase&& phase)
    -> PhaseRun<std::invoke_result_t<Phase&, reference::Mesh&>> {
  reference::Mesh mesh = reference::to_openmesh(input);
  PhaseRun<std::invoke_result_t<Phase&, reference::Mesh&>> run;
  run.result = phase(mesh);
  run.output = reference::to_soup(mesh);
  return run;
}

}  // namespace mesh567::verify
