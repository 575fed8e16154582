#pragma once
//! What the reader tests share: bytes read as one format under the file name "m.<format>", and the
//! message with which the reader rejects them.

#include <string>
#include <string_view>

#include "core/input_error.hpp"
#include "core/io/read_mesh.hpp"

namespace mesh567::verify {

inline std::string file_name_for(MeshFormat format) {
  switch (format) {
    case MeshFormat::obj: return "m.obj";
    case MeshFormat::off: return "m.off";
    case MeshFormat::ply: return "m.ply";
    case MeshFormat::stl: return "m.stl";
  }
  return "m";
}

inline ReadReport read_bytes(MeshFormat format, std::string_view bytes, const ReadOptions& options = {}) {
  return read_mesh_from_bytes(bytes, format, file_name_for(format), options);
}

//! The InputError's message, or "no error" when the bytes are accepted.
inline std::string read_error(MeshFormat format, std::string_view bytes, const ReadOptions& options = {}) {
  try {
    read_bytes(format, bytes, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace mesh567::verify
