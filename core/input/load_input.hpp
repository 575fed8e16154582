#pragma once
//! The input's contract, in one place for every front end: read the file, drop the vertices no face
//! uses, repair exact degeneracies when asked, and check what the pipelines accept (validate_input).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/input/repair_degenerate.hpp"
#include "core/io/read_mesh.hpp"
#include "core/triangle_soup.hpp"
#include "core/validate.hpp"

namespace mesh567 {

struct LoadOptions {
  ReadOptions read;  //!< weld, max_faces
  //! Remove the faces the input gate rejects (repair_degenerate_faces) when they are the mesh's only
  //! problems; a mesh with other problems is left as it is (and reported by them).
  bool repair = false;
  //! Throw InvalidMeshError unless the result passes validate_input (remesh, features); off for front
  //! ends that report on any mesh that reads (stats, compare).
  bool require_valid = true;
};

struct LoadedInput {
  //! What the reader returned (its soup moved into `soup` below) and did: format, polygons split, welding.
  ReadReport read;
  TriangleSoup soup;                    //!< ready for the pipelines when validation.valid
  std::size_t unreferenced_dropped = 0;  //!< before repair (repair drops the vertices it collapses away)
  std::optional<RepairReport> repair;    //!< when repair ran: asked for, and no other problem
  ValidationReport validation;           //!< validate_input(soup)
};

//! Reads `path` (read_mesh) and prepares it as above. Throws InputError for what read_mesh rejects and
//! for a degeneracy repair cannot remove (naming the face), InvalidMeshError (naming `path` and the first
//! problem in ProblemKind's order) when options.require_valid and the mesh is not valid.
//! O(read + validation), plus O((F + K) log F) for K repair operations.
LoadedInput load_input(const std::filesystem::path& path, const LoadOptions& options = {});

//! The same for a file's bytes (read_mesh_from_bytes); `name` is the file named in errors.
LoadedInput load_input_from_bytes(std::string_view bytes, MeshFormat format, const std::string& name,
                                  const LoadOptions& options = {});

}  // namespace mesh567
