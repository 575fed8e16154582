#include "core/input/load_input.hpp"

#include <algorithm>
#include <utility>

#include "core/input/invalid_mesh_error.hpp"

namespace mesh567 {
namespace {

LoadedInput prepare(ReadReport read, const std::string& name, const LoadOptions& options) {
  LoadedInput input;
  input.soup = std::move(read.soup);
  read.soup = {};
  input.read = std::move(read);
  input.unreferenced_dropped = drop_unreferenced_vertices(input.soup);
  input.validation = validate_input(input.soup);
  const auto& details = input.validation.details;
  const bool only_degenerate =
      std::all_of(details.begin(), details.end(), [](const Problem& problem) { return repairable(problem.kind); });
  if (options.repair && only_degenerate) {
    input.repair = repair_degenerate_faces(input.soup, name);
    if (input.repair->collapses + input.repair->flips > 0) {
      input.validation = validate_input(input.soup);
    }
  }
  if (options.require_valid && !input.validation.valid) throw InvalidMeshError(name, details.front());
  return input;
}

}  // namespace

LoadedInput load_input(const std::filesystem::path& path, const LoadOptions& options) {
  return prepare(read_mesh(path, options.read), path.string(), options);
}

LoadedInput load_input_from_bytes(std::string_view bytes, MeshFormat format, const std::string& name,
                                  const LoadOptions& options) {
  return prepare(read_mesh_from_bytes(bytes, format, name, options.read), name, options);
}

}  // namespace mesh567
