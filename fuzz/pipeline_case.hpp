#pragma once
// What fuzz_remesh and fuzz_differential take from libFuzzer's bytes: an OBJ mesh followed by
// kOptionBytes bytes that choose the options. A mesh that does not read, has more than kMaxFaces faces
// or is not one the pipelines accept (validate_input) is no case at all.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/input_error.hpp"
#include "core/io/read_mesh.hpp"
#include "core/triangle_soup.hpp"
#include "core/validate.hpp"

namespace mesh567::fuzz {

//! Enough for every pattern and several components; larger inputs only slow the search down.
inline constexpr std::size_t kMaxFaces = 2000;
inline constexpr std::size_t kMaxInputBytes = 64 * 1024;
inline constexpr std::size_t kOptionBytes = 7;

struct PipelineCase {
  TriangleSoup input;
  std::array<std::uint8_t, kOptionBytes> option_bytes{};
};

inline std::optional<PipelineCase> pipeline_case(const std::uint8_t* data, std::size_t size) {
  if (size < kOptionBytes || size > kMaxInputBytes) return std::nullopt;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size - kOptionBytes);
  PipelineCase c;
  std::copy(data + size - kOptionBytes, data + size, c.option_bytes.begin());
  ReadOptions read_options;
  read_options.max_faces = kMaxFaces;
  try {
    c.input = read_mesh_from_bytes(bytes, MeshFormat::obj, "fuzz", read_options).soup;
  } catch (const InputError&) {
    return std::nullopt;
  }
  drop_unreferenced_vertices(c.input);
  if (!validate_input(c.input).valid) return std::nullopt;
  return c;
}

}  // namespace mesh567::fuzz
