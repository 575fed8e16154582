#pragma once
//! Reading OBJ, OFF, PLY and STL files into a TriangleSoup. Every problem with the input is an InputError
//! naming the file and the line (text) or byte offset (binary); no input crashes, hangs or allocates more
//! than a small multiple of its own size.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/io/mesh_format.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567 {

struct ReadOptions {
  //! Merge vertices at exactly equal positions (weld_coincident_vertices). STL is always welded.
  bool weld = false;
  //! More faces (declared, or triangles after splitting polygons) than this is an InputError.
  std::uint64_t max_faces = 50'000'000;
};

struct ReadReport {
  TriangleSoup soup;
  MeshFormat format = MeshFormat::obj;
  std::uint64_t polygons_triangulated = 0;  //!< faces with more than 3 vertices that were split
  std::uint64_t vertices_merged = 0;        //!< by welding (STL always; the others only with weld = true)
  std::uint64_t faces_dropped = 0;          //!< faces that collapsed under welding
};

//! Reads the file, choosing the format by its extension (format_from_extension). Throws InputError for a
//! missing, unreadable or non-regular path, an unknown extension, and anything read_mesh_from_bytes
//! rejects. O(file size) time and memory, plus triangulation of polygons.
ReadReport read_mesh(const std::filesystem::path& path, const ReadOptions& options = {});

//! Parses `bytes` as `format`; `name` is the file named in errors. The result has at least one triangle,
//! finite positions, every index below positions.size(), and colors empty or one per vertex; it is not
//! otherwise validated (see validate.hpp). Throws InputError for malformed, truncated or empty input,
//! declared counts that the input is too small to hold or that exceed options.max_faces, and NaN or
//! infinite coordinates. An OBJ or OFF input with a NUL or invalid UTF-8 in its first kilobyte that has no
//! faces, or fails on that byte's line or before, is reported as "not a text OBJ file (byte N is 0xNN)" on
//! that byte's line.
ReadReport read_mesh_from_bytes(std::string_view bytes, MeshFormat format, const std::string& name,
                                const ReadOptions& options = {});

}  // namespace mesh567
