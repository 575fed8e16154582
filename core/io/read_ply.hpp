#pragma once
//! The Stanford PLY reader behind read_mesh_from_bytes.

#include <string>
#include <string_view>

#include "core/io/read_mesh.hpp"

namespace mesh567::io {

//! Reads ascii, binary_little_endian and binary_big_endian PLY 1.0. Positions come from the scalar x, y, z
//! properties of element "vertex" (any numeric type, any order among other properties), colours from
//! uchar red, green, blue when all three are present; faces from the list "vertex_indices" (or
//! "vertex_index", any integer count and index types) of element "face". Every other property and element,
//! lists included, is skipped. Element sizes are checked against the bytes after the header before
//! anything is allocated. Throws InputError naming the line (header, ascii) or byte offset (binary).
//! O(file size) plus triangulation.
ReadReport read_ply(std::string_view bytes, const std::string& name, const ReadOptions& options);

}  // namespace mesh567::io
