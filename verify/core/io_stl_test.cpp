// The STL reader: ASCII and binary (told apart by size, not by the "solid" prefix), always welded.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstring>
#include <limits>
#include <string>

#include "core/input_error.hpp"
#include "core/io/read_mesh.hpp"
#include "verify/support/read_bytes.hpp"

namespace mesh567 {
namespace {

ReadReport read(std::string_view bytes, const ReadOptions& options = {}) {
  return verify::read_bytes(MeshFormat::stl, bytes, options);
}

std::string error_of(std::string_view bytes, const ReadOptions& options = {}) {
  return verify::read_error(MeshFormat::stl, bytes, options);
}

void put_u32(std::string& out, std::uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) {
    out += static_cast<char>((value >> static_cast<unsigned>(shift)) & 0xFFU);
  }
}

void put_float(std::string& out, float value) { put_u32(out, std::bit_cast<std::uint32_t>(value)); }

//! A binary STL of the given triangles (normals zero), after an 80-byte header starting with `header`.
std::string binary_stl(const std::vector<std::array<Vec3, 3>>& triangles, const std::string& header = "") {
  std::string out = header;
  out.resize(80, ' ');
  put_u32(out, static_cast<std::uint32_t>(triangles.size()));
  for (const auto& triangle : triangles) {
    for (int i = 0; i < 3; ++i) {
      put_float(out, 0.0F);
    }
    for (const Vec3& p : triangle) {
      put_float(out, static_cast<float>(p.x));
      put_float(out, static_cast<float>(p.y));
      put_float(out, static_cast<float>(p.z));
    }
    out += std::string(2, '\0');
  }
  return out;
}

// Two triangles sharing the edge 1-2 of a unit square:
//   2 --- 3
//   | \   |
//   0 --- 1
const std::vector<std::array<Vec3, 3>> kSquare = {{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}, {{{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}};
constexpr std::string_view kAsciiSquare =
    "solid square\n"
    "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n"
    "    endloop\n  endfacet\n"
    "  facet normal 0 0 1\n    outer loop\n      vertex 1 0 0\n      vertex 1 1 0\n      vertex 0 1 0\n"
    "    endloop\n  endfacet\n"
    "endsolid square\n";

void expect_welded_square(const ReadReport& report) {
  EXPECT_EQ(report.format, MeshFormat::stl);
  EXPECT_EQ(report.soup.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}));
  EXPECT_EQ(report.soup.triangles, (std::vector<Triangle>{{0, 1, 2}, {1, 3, 2}}));
  EXPECT_EQ(report.vertices_merged, 2U);
  EXPECT_EQ(report.faces_dropped, 0U);
}

TEST(ReadStl, AsciiIsWelded) { expect_welded_square(read(kAsciiSquare)); }

TEST(ReadStl, BinaryIsWelded) { expect_welded_square(read(binary_stl(kSquare))); }

TEST(ReadStl, BinaryWhoseHeaderStartsWithSolidIsRecognisedBySize) {
  expect_welded_square(read(binary_stl(kSquare, "solid exported by a careless tool")));
}

TEST(ReadStl, AsciiKeywordsInAnyCaseNanNormalsAndSeveralSolids) {
  const ReadReport report = read(
      "SOLID a\nFACET NORMAL nan nan nan\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 0 1 0\nENDLOOP\nENDFACET\n"
      "ENDSOLID a\r\nsolid b\r\nfacet normal 0 0 1\r\nouter loop\r\nvertex 1 0 0\r\nvertex 1 1 0\r\nvertex 0 1 0\r\n"
      "endloop\r\nendfacet\r\nendsolid b\r\n");
  EXPECT_EQ(report.soup.triangles.size(), 2U);
  EXPECT_EQ(report.vertices_merged, 2U);
}

TEST(ReadStl, CollapsedTrianglesAreDroppedAndCounted) {
  const ReadReport report = read(binary_stl({kSquare[0], kSquare[1], {{{0, 0, 0}, {0, 0, 0}, {1, 1, 0}}}}));
  EXPECT_EQ(report.soup.triangles.size(), 2U);
  EXPECT_EQ(report.faces_dropped, 1U);
  EXPECT_EQ(report.vertices_merged, 5U);
}

TEST(ReadStlErrors, AllTrianglesCollapsed) {
  EXPECT_EQ(error_of(binary_stl({{{{0, 0, 0}, {0, 0, 0}, {1, 1, 0}}}})),
            "m.stl: all 1 faces collapsed when coincident vertices were merged (every face is degenerate)");
}

TEST(ReadStlErrors, BinarySizeDoesNotMatchTheCount) {
  std::string bytes = binary_stl(kSquare);
  bytes.pop_back();
  EXPECT_EQ(error_of(bytes), "m.stl: byte 80: binary STL header declares 2 triangles, which need 184 bytes, but the "
                             "file has 183");
  EXPECT_EQ(error_of("tiny"), "m.stl: byte 0: not an STL file: it does not start with 'solid' and is shorter than "
                              "the 84-byte header of a binary STL");
}

// A binary header that starts with "solid" makes the file look like ASCII; when its size does not match
// its count either, the bytes that are not text say that the binary reading's message is the one to give.
TEST(ReadStlErrors, TruncatedBinaryWithSolidHeaderIsReportedAsBinary) {
  std::string bytes = binary_stl(kSquare, "solid by a careless tool");
  bytes.pop_back();
  EXPECT_EQ(error_of(bytes), "m.stl: byte 80: binary STL header declares 2 triangles, which need 184 bytes, but the "
                             "file has 183");
  EXPECT_EQ(error_of("solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 \xe9\n"),
            "m.stl:4: expected a finite number for the vertex's z, found '\\xe9'");
}

TEST(ReadStlErrors, BinaryNanCoordinateNamesTheByte) {
  EXPECT_EQ(error_of(binary_stl({{{{0, 0, 0}, {1, std::numeric_limits<double>::infinity(), 0}, {0, 1, 0}}}})),
            "m.stl: byte 112: triangle 0 has a coordinate that is not a finite number");
}

TEST(ReadStlErrors, BinaryEmpty) { EXPECT_EQ(error_of(binary_stl({})), "m.stl: the file contains no faces"); }

TEST(ReadStlErrors, BinaryMoreTrianglesThanTheLimit) {
  ReadOptions options;
  options.max_faces = 1;
  EXPECT_EQ(error_of(binary_stl(kSquare), options),
            "m.stl: byte 80: the header declares 2 triangles, more than the face limit of 1");
  EXPECT_EQ(error_of(kAsciiSquare, options),
            "m.stl:10: the mesh has more triangles than the face limit of 1");
}

TEST(ReadStlErrors, AsciiProblemsNameTheLine) {
  EXPECT_EQ(error_of("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"),
            "m.stl:6: expected 'vertex' (a facet has exactly 3), found 'endloop'");
  EXPECT_EQ(error_of("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                     "vertex 1 1 1\n"),
            "m.stl:7: expected 'endloop' (a facet has exactly 3 vertices), found 'vertex'");
  EXPECT_EQ(error_of("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\n"),
            "m.stl:5: expected a finite number for the vertex's y, found 'nan'");
  EXPECT_EQ(error_of("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"),
            "m.stl:4: file ends where 'vertex' should be");
  EXPECT_EQ(error_of("solid x\nfacet normal 0 0 1\ninner loop\n"), "m.stl:3: expected 'outer', found 'inner'");
  EXPECT_EQ(error_of("solid x\nfoo\n"), "m.stl:2: expected 'facet' or 'endsolid', found 'foo'");
  EXPECT_EQ(error_of("solid x\nendsolid x\ngarbage\n"), "m.stl:3: expected 'solid', found 'garbage'");
  EXPECT_EQ(error_of("solid x\n"), "m.stl:1: file ends where 'facet' or 'endsolid' should be");
  EXPECT_EQ(error_of("solid x\nendsolid\n"), "m.stl: the file contains no faces");
}

}  // namespace
}  // namespace mesh567
