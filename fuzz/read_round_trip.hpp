#pragma once
// What every reader fuzz target does with its input: parse it; if that succeeds, check what the reader
// promises, validate, write it in each writable format and read it back, which must give the same bits.
// Any broken promise traps, so libFuzzer (or the replay runner) reports it.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/input_error.hpp"
#include "core/io/read_mesh.hpp"
#include "core/io/write_mesh.hpp"
#include "core/same_bits.hpp"
#include "core/validate.hpp"

namespace mesh567::fuzz {

//! Larger inputs add no new paths, only time: polygons are triangulated in up to quadratic time.
constexpr std::size_t kMaxInputBytes = 32 * 1024;

inline void require(bool condition) {
  if (!condition) {
    __builtin_trap();
  }
}

inline void check_reader_promises(const TriangleSoup& soup) {
  require(!soup.triangles.empty());
  require(soup.colors.empty() || soup.colors.size() == soup.positions.size());
  for (const Vec3& p : soup.positions) {
    require(is_finite(p));
  }
  for (const Triangle& t : soup.triangles) {
    for (const VertexIndex corner : t) {
      require(corner < soup.positions.size());
    }
  }
}

inline void read_round_trip(const std::uint8_t* data, std::size_t size, MeshFormat format) {
  if (size > kMaxInputBytes) {
    return;
  }
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  ReadOptions options;
  options.max_faces = 1U << 16U;
  // Chosen from the input so that a crash replays exactly; the length's parity leaves the content free.
  options.weld = size % 2 == 1;
  ReadReport report;
  try {
    report = read_mesh_from_bytes(bytes, format, "fuzz", options);
  } catch (const InputError&) {
    return;
  }
  check_reader_promises(report.soup);
  static_cast<void>(validate(report.soup));
  ReadOptions reread;
  reread.max_faces = options.max_faces;
  for (const MeshFormat out : {MeshFormat::obj, MeshFormat::off, MeshFormat::ply}) {
    const std::string written = write_mesh_to_bytes(report.soup, out);
    try {
      const ReadReport again = read_mesh_from_bytes(written, out, "rewritten", reread);
      require(same_bits(again.soup, report.soup));
      require(again.polygons_triangulated == 0);
    } catch (const InputError&) {
      require(false);
    }
  }
}

}  // namespace mesh567::fuzz
