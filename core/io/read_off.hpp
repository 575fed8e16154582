#pragma once
//! The Geomview OFF reader behind read_mesh_from_bytes.

#include <string>
#include <string_view>

#include "core/io/read_mesh.hpp"

namespace mesh567::io {

//! Reads OFF with the optional ST, C and N prefixes (COFF, NOFF, CNOFF, STCOFF...): one vertex per line
//! ("x y z [nx ny nz] [r g b [a]] [s t]", colours as integers 0..255 or numbers 0..1, kept only for C),
//! one face per line ("n i0 .. i(n-1)", anything after the indices such as a face colour ignored).
//! '#' comments and blank lines may appear anywhere; the counts may follow the keyword on its line.
//! Declared counts are checked against the bytes left before anything is allocated. Throws InputError
//! naming the line. O(file size) plus triangulation.
ReadReport read_off(std::string_view bytes, const std::string& name, const ReadOptions& options);

}  // namespace mesh567::io
