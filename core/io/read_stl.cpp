#include "core/io/read_stl.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/input_error.hpp"
#include "core/io/text_lines.hpp"

namespace mesh567::io {

namespace {

constexpr std::uint64_t kHeaderBytes = 84;
constexpr std::uint64_t kTriangleBytes = 50;

std::uint32_t little_u32(const char* bytes) {
  std::array<unsigned char, 4> b{};
  std::memcpy(b.data(), bytes, 4);
  return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8U | std::uint32_t{b[2]} << 16U | std::uint32_t{b[3]} << 24U;
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) {
      return false;
    }
  }
  return true;
}

bool starts_with_solid(std::string_view bytes) {
  TokenReader tokens(bytes);
  const std::optional<std::string_view> first = tokens.next();
  return first && equals_ignoring_case(*first, "solid");
}

ReadReport read_binary(std::string_view bytes, const std::string& name, std::uint64_t count) {
  ReadReport report;
  report.format = MeshFormat::stl;
  TriangleSoup& soup = report.soup;
  soup.positions.reserve(static_cast<std::size_t>(3 * count));
  soup.triangles.reserve(static_cast<std::size_t>(count));
  for (std::uint64_t t = 0; t < count; ++t) {
    // 12 bytes of normal (ignored), three vertices of three little-endian floats, 2 attribute bytes.
    const std::uint64_t start = kHeaderBytes + t * kTriangleBytes + 12;
    for (std::uint64_t corner = 0; corner < 3; ++corner) {
      std::array<double, 3> xyz{};
      for (std::uint64_t axis = 0; axis < 3; ++axis) {
        const std::uint64_t at = start + 12 * corner + 4 * axis;
        xyz[axis] = static_cast<double>(std::bit_cast<float>(little_u32(bytes.data() + at)));
        if (!std::isfinite(xyz[axis])) {
          throw InputError({name, std::nullopt, at},
                           "triangle " + std::to_string(t) + " has a coordinate that is not a finite number");
        }
      }
      soup.positions.push_back({xyz[0], xyz[1], xyz[2]});
    }
    const auto first = static_cast<VertexIndex>(3 * t);
    soup.triangles.push_back({first, first + 1, first + 2});
  }
  return report;
}

class AsciiStlParser {
 public:
  AsciiStlParser(std::string_view bytes, const std::string& name, const ReadOptions& options)
      : tokens_(bytes), name_(name), options_(options) {}

  ReadReport parse() {
    ReadReport report;
    report.format = MeshFormat::stl;
    while (const std::optional<std::string_view> token = tokens_.next()) {
      if (!equals_ignoring_case(*token, "solid")) {
        fail("expected 'solid', found " + quoted(*token));
      }
      tokens_.skip_rest_of_line();
      solid(report.soup);
    }
    return report;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError({name_, tokens_.line(), std::nullopt}, message);
  }

  std::string_view take(std::string_view expected) {
    const std::optional<std::string_view> token = tokens_.next();
    if (!token) {
      fail("file ends where " + std::string(expected) + " should be");
    }
    return *token;
  }

  void expect(std::string_view keyword) {
    const std::string_view token = take("'" + std::string(keyword) + "'");
    if (!equals_ignoring_case(token, keyword)) {
      fail("expected '" + std::string(keyword) + "', found " + quoted(token));
    }
  }

  void solid(TriangleSoup& soup) {
    for (;;) {
      const std::string_view token = take("'facet' or 'endsolid'");
      if (equals_ignoring_case(token, "endsolid")) {
        tokens_.skip_rest_of_line();
        return;
      }
      if (!equals_ignoring_case(token, "facet")) {
        fail("expected 'facet' or 'endsolid', found " + quoted(token));
      }
      facet(soup);
    }
  }

  void facet(TriangleSoup& soup) {
    expect("normal");
    // The normal is recomputed from the vertices by every consumer, so exporters' NaN normals are fine.
    for (int axis = 0; axis < 3; ++axis) {
      take("a normal component");
    }
    expect("outer");
    expect("loop");
    if (soup.triangles.size() >= options_.max_faces) {
      fail("the mesh has more triangles than the face limit of " + std::to_string(options_.max_faces));
    }
    for (int corner = 0; corner < 3; ++corner) {
      const std::string_view keyword = take("'vertex'");
      if (!equals_ignoring_case(keyword, "vertex")) {
        fail("expected 'vertex' (a facet has exactly 3), found " + quoted(keyword));
      }
      std::array<double, 3> xyz{};
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const std::string_view token = take("a vertex coordinate");
        const std::optional<double> value = parse_finite_double(token);
        if (!value) {
          fail(std::string("expected a finite number for the vertex's ") + "xyz"[axis] + ", found " + quoted(token));
        }
        xyz[axis] = *value;
      }
      soup.positions.push_back({xyz[0], xyz[1], xyz[2]});
    }
    const std::string_view end = take("'endloop'");
    if (!equals_ignoring_case(end, "endloop")) {
      fail("expected 'endloop' (a facet has exactly 3 vertices), found " + quoted(end));
    }
    expect("endfacet");
    const auto first = static_cast<VertexIndex>(soup.positions.size() - 3);
    soup.triangles.push_back({first, first + 1, first + 2});
  }

  TokenReader tokens_;
  const std::string& name_;
  const ReadOptions& options_;
};

}  // namespace

ReadReport read_stl(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  if (bytes.size() >= kHeaderBytes) {
    const std::uint64_t count = little_u32(bytes.data() + 80);
    if (kHeaderBytes + kTriangleBytes * count == bytes.size()) {
      if (count > options.max_faces) {
        throw InputError({name, std::nullopt, 80}, "the header declares " + std::to_string(count) +
                                                       " triangles, more than the face limit of " +
                                                       std::to_string(options.max_faces));
      }
      if (3 * count > std::uint64_t{std::numeric_limits<VertexIndex>::max()}) {
        throw InputError({name, std::nullopt, 80}, std::to_string(count) +
                                                       " triangles have more corners than 32-bit indices can address");
      }
      return read_binary(bytes, name, count);
    }
  }
  if (starts_with_solid(bytes)) {
    try {
      return AsciiStlParser(bytes, name, options).parse();
    } catch (const InputError& error) {
      // Some exporters start a binary header with "solid". When such a file fails as ASCII no later than
      // its first byte that is not text, and is long enough for a header, the binary reading says what is
      // wrong with it.
      const std::optional<std::size_t> at = first_non_text_byte(bytes);
      if (!at || bytes.size() < kHeaderBytes || line_at(bytes, *at) < error.where().line.value_or(1)) {
        throw;
      }
    }
  }
  if (bytes.size() < kHeaderBytes) {
    throw InputError({name, std::nullopt, 0}, "not an STL file: it does not start with 'solid' and is shorter "
                                              "than the 84-byte header of a binary STL");
  }
  const std::uint64_t count = little_u32(bytes.data() + 80);
  throw InputError({name, std::nullopt, 80},
                   "binary STL header declares " + std::to_string(count) + " triangles, which need " +
                       std::to_string(kHeaderBytes + kTriangleBytes * count) + " bytes, but the file has " +
                       std::to_string(bytes.size()));
}

}  // namespace mesh567::io
