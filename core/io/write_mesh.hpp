#pragma once
//! Writing a TriangleSoup as OBJ, OFF or binary PLY, exactly: reading the result back gives the same soup.

#include <filesystem>
#include <string>

#include "core/io/mesh_format.hpp"
#include "core/io/output_error.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567 {

//! The file's bytes: OBJ and OFF as text with the shortest decimal that reads back to the same double,
//! PLY as binary_little_endian with double coordinates. Colours, when soup.colors is non-empty, are written
//! as "v x y z r g b" (r/255...) in OBJ, COFF integers 0..255 in OFF, uchar red green blue in PLY.
//! Throws std::invalid_argument for MeshFormat::stl (not writable), a non-finite coordinate, an index out
//! of range, or colors neither empty nor one per vertex. O(size of the soup).
std::string write_mesh_to_bytes(const TriangleSoup& soup, MeshFormat format);

//! Writes the soup in the format named by the path's extension (.obj, .off or .ply), replacing the file
//! atomically (write_file_atomically): on failure the destination is untouched and no temporary file is
//! left. Throws OutputError naming the path for an extension that is not writable or any failure to write,
//! and std::invalid_argument as write_mesh_to_bytes.
void write_mesh(const std::filesystem::path& path, const TriangleSoup& soup);

}  // namespace mesh567
