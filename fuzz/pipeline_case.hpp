#pragma once
// What fuzz_remesh and fuzz_differential take from libFuzzer's bytes: an OBJ mesh followed by
// kOptionBytes bytes that choose the options. The mesh is loaded as the command line loads it
// (load_input), repaired when bit 7 of the last option byte is set (kRepairBit: --repair). A mesh that does
// not read, has more than kMaxFaces faces, cannot be repaired or is not one the pipelines accept
// (validate_input) is no case at all.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>

#include "core/input/load_input.hpp"
#include "core/input_error.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567::fuzz {

//! Enough for every pattern and several components; larger inputs only slow the search down.
inline constexpr std::size_t kMaxFaces = 2000;
inline constexpr std::size_t kMaxInputBytes = 64 * 1024;
inline constexpr std::size_t kOptionBytes = 7;
//! In the last option byte, whose low bits choose the enhancement iterations.
inline constexpr std::uint8_t kRepairBit = 0x80;

struct PipelineCase {
  TriangleSoup input;
  std::array<std::uint8_t, kOptionBytes> option_bytes{};
  //! As read, before repair: what the repaired input must stay on (when repair ran).
  std::optional<TriangleSoup> unrepaired;
};

inline std::optional<PipelineCase> pipeline_case(const std::uint8_t* data, std::size_t size) {
  if (size < kOptionBytes || size > kMaxInputBytes) return std::nullopt;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size - kOptionBytes);
  PipelineCase c;
  std::copy(data + size - kOptionBytes, data + size, c.option_bytes.begin());
  LoadOptions options;
  options.read.max_faces = kMaxFaces;
  options.repair = (c.option_bytes.back() & kRepairBit) != 0;
  try {
    LoadOptions unrepaired = options;
    unrepaired.repair = false;
    unrepaired.require_valid = false;
    LoadedInput input = load_input_from_bytes(bytes, MeshFormat::obj, "fuzz", options);
    if (input.repair && input.repair->collapses + input.repair->flips > 0) {
      c.unrepaired = load_input_from_bytes(bytes, MeshFormat::obj, "fuzz", unrepaired).soup;
    }
    c.input = std::move(input.soup);
  } catch (const InputError&) {
    return std::nullopt;
  }
  return c;
}

}  // namespace mesh567::fuzz
