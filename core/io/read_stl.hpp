#pragma once
//! The STL reader behind read_mesh_from_bytes.

#include <string>
#include <string_view>

#include "core/io/read_mesh.hpp"

namespace mesh567::io {

//! Reads binary STL (recognised by its size, 84 + 50 n bytes for the n triangles its header declares, even
//! when the header starts with "solid") or ASCII STL (one or more solid ... endsolid blocks; keywords in
//! any letter case; facet normals ignored). Returns the unwelded soup, three vertices per triangle; the
//! caller welds it. Throws InputError naming the line (ASCII) or byte offset (binary). O(file size).
ReadReport read_stl(std::string_view bytes, const std::string& name, const ReadOptions& options);

}  // namespace mesh567::io
