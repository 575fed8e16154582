// The OFF reader: header variants, colours, polygons, comments, and every class of malformed input.
#include <gtest/gtest.h>

#include <string>

#include "core/input_error.hpp"
#include "core/io/read_mesh.hpp"
#include "verify/support/read_bytes.hpp"

namespace mesh567 {
namespace {

ReadReport read(std::string_view text, const ReadOptions& options = {}) {
  return verify::read_bytes(MeshFormat::off, text, options);
}

std::string error_of(std::string_view text, const ReadOptions& options = {}) {
  return verify::read_error(MeshFormat::off, text, options);
}

// A tetrahedron, outward triangles (3 above the base triangle 0 1 2):
//     2
//     | .3
//     0 --- 1
constexpr std::string_view kTetrahedron =
    "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";

TEST(ReadOff, Tetrahedron) {
  const ReadReport report = read(kTetrahedron);
  EXPECT_EQ(report.format, MeshFormat::off);
  EXPECT_EQ(report.soup.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
  EXPECT_EQ(report.soup.triangles, (std::vector<Triangle>{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}));
  EXPECT_TRUE(report.soup.colors.empty());
  EXPECT_EQ(report.vertices_merged, 0U);
}

TEST(ReadOff, CommentsAndBlankLinesAnywhereCrlfAndBom) {
  const ReadReport report = read(
      "\xEF\xBB\xBF# comment\r\n\r\nOFF # keyword\r\n# counts next\r\n3 1 0\r\n\r\n0 0 0\r\n# between\r\n"
      "1 0 0 # trailing\r\n   \r\n0 1 0\r\n\r\n3 0 1 2\r\n# after\r\n");
  EXPECT_EQ(report.soup.positions.size(), 3U);
  EXPECT_EQ(report.soup.triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST(ReadOff, CountsOnTheKeywordLineAndEdgeCountOptional) {
  EXPECT_EQ(read("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").soup.triangles.size(), 1U);
  EXPECT_EQ(read("OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").soup.triangles.size(), 1U);
}

TEST(ReadOff, FaceColoursAfterTheIndicesAreIgnored) {
  const ReadReport report = read("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n");
  EXPECT_EQ(report.soup.triangles, (std::vector<Triangle>{{0, 1, 2}}));
  EXPECT_TRUE(report.soup.colors.empty());
}

TEST(ReadOff, CoffVertexColoursAsIntegersOrFractions) {
  const ReadReport integers = read("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 7 255\n3 0 1 2\n");
  EXPECT_EQ(integers.soup.colors, (std::vector<Rgb>{{255, 0, 0}, {0, 255, 0}, {0, 0, 7}}));
  const ReadReport fractions = read("COFF\n3 1 0\n0 0 0 1.0 0 0\n1 0 0 0 1.0 0 1\n0 1 0 0 0 0.5\n3 0 1 2\n");
  EXPECT_EQ(fractions.soup.colors, (std::vector<Rgb>{{255, 0, 0}, {0, 255, 0}, {0, 0, 128}}));
}

TEST(ReadOff, NoffAndStcnoffSkipNormalsAndTextureCoordinates) {
  const ReadReport normals = read("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  EXPECT_EQ(normals.soup.positions[1], (Vec3{1, 0, 0}));
  const ReadReport all = read(
      "STCNOFF\n3 1 0\n0 0 0 0 0 1 9 8 7 6 0.5 0.5\n1 0 0 0 0 1 9 8 7 6 0 0\n0 1 0 0 0 1 9 8 7 6 1 1\n3 0 1 2\n");
  EXPECT_EQ(all.soup.positions[2], (Vec3{0, 1, 0}));
  EXPECT_EQ(all.soup.colors[0], (Rgb{9, 8, 7}));
}

TEST(ReadOff, PolygonsAreTriangulated) {
  // A square with a T-vertex 4 on its bottom edge; only ears that avoid it are valid:
  //   3 ------ 2
  //   |        |
  //   0 --4--- 1
  const ReadReport report = read("OFF\n5 1 0\n0 0 0\n2 0 0\n2 2 0\n0 2 0\n1 0 0\n5 0 4 1 2 3\n");
  EXPECT_EQ(report.polygons_triangulated, 1U);
  ASSERT_EQ(report.soup.triangles.size(), 3U);
  for (const Triangle& t : report.soup.triangles) {
    const Vec3 n = cross(report.soup.positions[t[1]] - report.soup.positions[t[0]],
                         report.soup.positions[t[2]] - report.soup.positions[t[0]]);
    EXPECT_GT(n.z, 0.0) << "a triangle is degenerate or flipped";
  }
}

TEST(ReadOff, DuplicatePositionsStayDistinctUnlessWeldIsAsked) {
  // Two triangles sharing an edge, the shared vertices written twice (3 = 1, 4 = 2).
  constexpr std::string_view kText = "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 3 5 4\n";
  const ReadReport plain = read(kText);
  EXPECT_EQ(plain.soup.positions.size(), 6U);
  EXPECT_EQ(plain.vertices_merged, 0U);
  ReadOptions weld;
  weld.weld = true;
  const ReadReport welded = read(kText, weld);
  EXPECT_EQ(welded.soup.positions.size(), 4U);
  EXPECT_EQ(welded.vertices_merged, 2U);
  EXPECT_EQ(welded.soup.triangles, (std::vector<Triangle>{{0, 1, 2}, {1, 3, 2}}));
}

TEST(ReadOffErrors, BadKeyword) {
  EXPECT_EQ(error_of("OF\n3 1 0\n"), "m.off:1: expected the keyword OFF (or COFF, NOFF, STOFF...), found 'OF'");
  EXPECT_EQ(error_of("4OFF\n"), "m.off:1: '4OFF' (vertices of other than 3 dimensions) is not supported");
  EXPECT_EQ(error_of("# only a comment\n"), "m.off:1: file ends where the OFF header keyword should be");
  // Lines are numbered from 1: the end of an empty file is on line 1 too.
  EXPECT_EQ(error_of(""), "m.off:1: file ends where the OFF header keyword should be");
  EXPECT_EQ(error_of("\x89PNG\r\n"), "m.off:1: not a text OFF file (byte 0 is 0x89)");
}

TEST(ReadOffErrors, BadCounts) {
  EXPECT_EQ(error_of("OFF\n3\n"), "m.off:2: expected the vertex, face and edge counts, found only 1 number");
  EXPECT_EQ(error_of("OFF\n3 -1 0\n"),
            "m.off:2: expected the vertex, face and edge counts (non-negative integers), found '-1'");
  EXPECT_EQ(error_of("OFF\n"), "m.off:1: file ends where the vertex and face counts should be");
}

TEST(ReadOffErrors, CountsTooLargeForTheFileAreRejectedBeforeAllocating) {
  EXPECT_EQ(error_of("OFF\n1000000000 1 0\n0 0 0\n"),
            "m.off:2: the header declares 1000000000 vertices and 1 faces, which need at least 6000000007 bytes, "
            "but only 6 bytes follow");
  EXPECT_EQ(error_of("OFF\n3 9999999 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
            "m.off:2: the header declares 3 vertices and 9999999 faces, which need at least 80000009 bytes, "
            "but only 26 bytes follow");
  EXPECT_EQ(error_of("OFF\n99999999999 1 0\n"), "m.off:2: 99999999999 vertices are more than 32-bit indices can address");
}

TEST(ReadOffErrors, MoreFacesThanTheLimit) {
  ReadOptions options;
  options.max_faces = 3;
  EXPECT_EQ(error_of(kTetrahedron, options),
            "m.off:2: the header declares 4 faces, more than the face limit of 3");
}

TEST(ReadOffErrors, Truncated) {
  EXPECT_EQ(error_of("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n# long enough comment\n"),
            "m.off:7: file ends where face 1 of 2 should be");
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 0 0\n3 0 1 2 3 4 5 6 7\n"),
            "m.off:5: vertex line has 9 numbers; expected x y z");
}

TEST(ReadOffErrors, BadVertexLines) {
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2 #\n"), "m.off:4: vertex line has 2 numbers; expected x y z");
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
            "m.off:4: expected a finite number for the vertex's y, found 'nan'");
  EXPECT_EQ(error_of("OFF\n3 1 0\n0 0 0\n1 0 -inf\n0 1 0\n3 0 1 2\n"),
            "m.off:4: expected a finite number for the vertex's z, found '-inf'");
  EXPECT_EQ(error_of("COFF\n3 1 0\n0 0 0 1 2\n# long enough comment\n"), "m.off:3: vertex line has 5 numbers; expected x y z r g b [a]");
  EXPECT_EQ(error_of("COFF\n3 1 0\n0 0 0 300 0 0 255\n1 0 0 0 0 0\n0 1 0 0 0 0\n3 0 1 2\n"),
            "m.off:3: vertex colour '300' is outside 0..255");
  EXPECT_EQ(error_of("COFF\n3 1 0\n0 0 0 1.5 0 0\n1 0 0 0 0 0\n0 1 0 0 0 0\n3 0 1 2\n"),
            "m.off:3: vertex colour '1.5' is not a number in 0..1 (or an integer in 0..255)");
}

TEST(ReadOffErrors, BadFaceLines) {
  const std::string head = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(error_of(head + "3 0 1 3\n"), "m.off:6: face refers to vertex 3 but the file has 3 vertices (numbered from 0)");
  EXPECT_EQ(error_of(head + "3 0 -1 2\n"),
            "m.off:6: face refers to vertex -1 but the file has 3 vertices (numbered from 0)");
  EXPECT_EQ(error_of(head + "4 0 1 2\n"), "m.off:6: face declares 4 vertices but lists 3");
  EXPECT_EQ(error_of(head + "2 0 1 #\n"), "m.off:6: face has 2 vertices; a face needs at least 3");
  EXPECT_EQ(error_of(head + "x 0 1 2\n"), "m.off:6: expected the face's vertex count, found 'x'");
  EXPECT_EQ(error_of(head + "3 0 1 b\n"), "m.off:6: expected a vertex index, found 'b'");
}

TEST(ReadOffErrors, PolygonThatCannotBeTriangulated) {
  // A bow tie: its edges 1-2 and 3-0 cross, so no corner is a valid ear.
  EXPECT_EQ(error_of("OFF\n4 1 0\n0 0 0\n1 1 0\n1 0 0\n0 1 0\n4 0 1 2 3\n"),
            "m.off:7: face with 4 vertices cannot be triangulated: it is degenerate or overlaps itself");
}

TEST(ReadOffErrors, NoFaces) {
  EXPECT_EQ(error_of("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "m.off: the file contains no faces");
}

}  // namespace
}  // namespace mesh567
