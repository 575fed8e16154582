#pragma once
//! The Wavefront OBJ reader behind read_mesh_from_bytes.

#include <string>
#include <string_view>

#include "core/io/read_mesh.hpp"

namespace mesh567::io {

//! Reads `v` (x y z, x y z w, or x y z r g b with colours in 0..1) and `f` (v, v/vt, v//vn, v/vt/vn;
//! negative indices count back from the last vertex) statements; skips every other statement. Handles
//! '#' comments, CRLF, a UTF-8 BOM and '\' line continuations. Colours are kept only when every vertex
//! has them. Throws InputError naming the line. O(file size) plus triangulation.
ReadReport read_obj(std::string_view bytes, const std::string& name, const ReadOptions& options);

}  // namespace mesh567::io
