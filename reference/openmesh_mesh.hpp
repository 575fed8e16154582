#pragma once
//! The reference pipeline's mesh type and its exchange with TriangleSoup.
//!
//! Vertex numbering is the contract between the two implementations (see ALGORITHM.md): a soup's vertex i
//! is OpenMesh vertex handle i, new vertices are appended in creation order, and converting back lists the
//! vertices that are not deleted in ascending handle order (never after OpenMesh's garbage_collection, which
//! does not preserve order).

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "core/triangle_soup.hpp"

namespace mesh567::reference {

struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
  FaceAttributes(OpenMesh::Attributes::Status);
};

using Mesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

inline Vec3 to_vec3(const Mesh::Point& p) { return {p[0], p[1], p[2]}; }
inline Mesh::Point to_point(const Vec3& v) { return {v.x, v.y, v.z}; }

//! Builds the mesh from a soup that validate() accepted. Throws std::invalid_argument when OpenMesh
//! refuses a face (which only happens for a soup that is not a valid closed manifold).
Mesh to_openmesh(const TriangleSoup& soup);

//! Lists the live vertices in ascending handle order and every live face as its three vertices, starting
//! from the smallest index and keeping the orientation; faces are sorted so the result does not depend
//! on OpenMesh's face numbering.
TriangleSoup to_soup(const Mesh& mesh);

}  // namespace mesh567::reference
