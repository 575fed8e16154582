#pragma once
//! Enhancement's length pass (ALGORITHM.md 5.5.0) on the reference mesh: collapses of short edges and
//! splits of long ones, each a compound operation that keeps every valence in 5..7.

#include <cstddef>
#include <vector>

#include "core/phases/enhance.hpp"
#include "core/phases/input_surface.hpp"
#include "core/phases/inversion_check.hpp"
#include "core/phases/length_rules.hpp"
#include "core/vec3.hpp"
#include "reference/openmesh_mesh.hpp"

namespace mesh567::reference {

//! One length pass: first the short edges are collapsed, then the long ones split, in the orders of 5.5.0,
//! each only while the face count stays within targets' band and the endpoints' roles allow it (5.5.0
//! "Roles": pipeline vertex i is a feature when i < input size and input_surface.features()[i], then a
//! crease vertex when input_surface.creases()[i] has a value, else fixed; collapse_attempts and
//! split_allowed decide). A free vertex collapses into any neighbour, a crease vertex only into a feature
//! neighbour along a crease edge of the mesh (is_crease_edge, input_surface.rigidity()), a fixed vertex
//! never; a feature survivor keeps its position and correspondence. `normals` are the input's vertex normals
//! (5.3), `correspondence` one input vertex per vertex slot. A collapse deletes the removed vertex (its
//! slot stays, no garbage collection); a split appends its new vertex, so its index is the slot count,
//! and appends its correspondence. `live_faces` must be the live face count and is kept so;
//! result.collapses and result.splits count the operations. O(E log E) for the two sorted edge lists, then
//! O(1) per edge visited (the valences are at most 7).
void length_pass(Mesh& mesh, const InputSurface& input_surface, const std::vector<Vec3>& normals,
                 InversionCheck& inversion, const LengthTargets& targets, std::vector<VertexIndex>& correspondence,
                 std::size_t& live_faces, EnhanceResult& result);

}  // namespace mesh567::reference
