// The OBJ reader: every statement form it accepts and every class of malformed input it rejects.
#include <gtest/gtest.h>

#include <string>

#include "core/input_error.hpp"
#include "core/io/read_mesh.hpp"
#include "verify/support/read_bytes.hpp"

namespace mesh567 {
namespace {

ReadReport read(std::string_view text, const ReadOptions& options = {}) {
  return verify::read_bytes(MeshFormat::obj, text, options);
}

std::string error_of(std::string_view text, const ReadOptions& options = {}) {
  return verify::read_error(MeshFormat::obj, text, options);
}

// A unit square in z = 0, as one quad:
//   4 --- 3
//   |     |
//   1 --- 2
constexpr std::string_view kSquareVertices = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

TEST(ReadObj, TrianglesAndPositions) {
  const ReadReport report = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(report.format, MeshFormat::obj);
  EXPECT_EQ(report.soup.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(report.soup.triangles, (std::vector<Triangle>{{0, 1, 2}}));
  EXPECT_TRUE(report.soup.colors.empty());
  EXPECT_EQ(report.polygons_triangulated, 0U);
}

TEST(ReadObj, FaceVertexForms) {
  const ReadReport report = read(std::string(kSquareVertices) + "f 1/1 2/2 3/3\nf 1//7 3//7 4//7\nf 2/1/1 3/2/2 4/3/3\n");
  EXPECT_EQ(report.soup.triangles, (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}, {1, 2, 3}}));
}

TEST(ReadObj, NegativeIndicesCountBackFromTheLastVertex) {
  const ReadReport report = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nf -4 -1 -3\n");
  EXPECT_EQ(report.soup.triangles, (std::vector<Triangle>{{0, 1, 2}, {0, 3, 1}}));
}

TEST(ReadObj, CommentsCrlfBomAndSkippedStatements) {
  const std::string text =
      "\xEF\xBB\xBF# header comment\r\nmtllib a.mtl\r\no thing\r\ng group\r\ns 1\r\nusemtl red\r\n"
      "v 0 0 0 # trailing comment\r\nvt 0.5 0.5\r\nvn 0 0 1\r\nvp 0.1\r\nv 1 0 0\r\nv 0 1 0\r\n"
      "l 1 2\r\nweird_statement 1 2 3\r\n\r\n   \r\nf 1 2 3 # comment\r\n";
  const ReadReport report = read(text);
  EXPECT_EQ(report.soup.positions.size(), 3U);
  EXPECT_EQ(report.soup.triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST(ReadObj, BackslashContinuesALineAndErrorsNameItsFirstLine) {
  const ReadReport report = read("v 0 0 0\nv 1 \\\n0 0\nv 0 1 0\nf 1 \\\n 2 \\\n 3\n");
  EXPECT_EQ(report.soup.positions[1], (Vec3{1, 0, 0}));
  EXPECT_EQ(report.soup.triangles, (std::vector<Triangle>{{0, 1, 2}}));
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n 2 \\\n 9\n"),
            "m.obj:4: face refers to vertex 9 but the file has 3 vertices");
}

TEST(ReadObj, FourthCoordinateIgnoredAndSixNumbersAreAColour) {
  EXPECT_EQ(read("v 0 0 0 1\nv 1 0 0 1\nv 0 1 0 1\nf 1 2 3\n").soup.positions[1], (Vec3{1, 0, 0}));
  const ReadReport report = read("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 0.5\nf 1 2 3\n");
  EXPECT_EQ(report.soup.colors, (std::vector<Rgb>{{255, 0, 0}, {0, 255, 0}, {0, 0, 128}}));
}

TEST(ReadObj, ColoursDroppedWhenOnlySomeVerticesHaveThem) {
  EXPECT_TRUE(read("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").soup.colors.empty());
}

TEST(ReadObj, PolygonsAreTriangulatedAndCounted) {
  const ReadReport report = read(std::string(kSquareVertices) + "v 2 0.5 0\nf 1 2 5 3 4\nf 1 2 3\n");
  EXPECT_EQ(report.polygons_triangulated, 1U);
  EXPECT_EQ(report.soup.triangles.size(), 4U);
}

TEST(ReadObj, ReadsQuicklyAMillionFaces) {
  // A 1000 x 500 grid of vertices, two triangles per cell: about 10^6 faces.
  std::string text;
  constexpr int kColumns = 1000;
  constexpr int kRows = 500;
  for (int row = 0; row < kRows; ++row) {
    for (int column = 0; column < kColumns; ++column) {
      text += "v " + std::to_string(column) + " " + std::to_string(row) + " 0.25\n";
    }
  }
  for (int row = 0; row + 1 < kRows; ++row) {
    for (int column = 0; column + 1 < kColumns; ++column) {
      const int a = row * kColumns + column + 1;
      text += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + kColumns) + "\n";
      text += "f " + std::to_string(a + 1) + " " + std::to_string(a + kColumns + 1) + " " +
              std::to_string(a + kColumns) + "\n";
    }
  }
  const ReadReport report = read(text);
  EXPECT_EQ(report.soup.triangles.size(), std::size_t{2} * (kRows - 1) * (kColumns - 1));
}

TEST(ReadObjErrors, IndexZero) {
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
            "m.obj:4: face index 0 is not allowed: OBJ indices start at 1 (negative ones count back)");
}

TEST(ReadObjErrors, IndexOutOfRange) {
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 4\n"),
            "m.obj:5: face refers to vertex 4 but the file has 3 vertices");
}

TEST(ReadObjErrors, RelativeIndexBeforeTheFirstVertex) {
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"),
            "m.obj:4: relative face index -4 reaches before the first vertex (3 defined so far)");
}

TEST(ReadObjErrors, IndexTooLarge) {
  EXPECT_EQ(error_of("v 0 0 0\nf 1 1 99999999999\n"),
            "m.obj:2: face index 99999999999 is larger than 32-bit indices allow");
}

TEST(ReadObjErrors, NotAnIndex) {
  EXPECT_EQ(error_of("v 0 0 0\nf 1 a 1\n"), "m.obj:2: expected a vertex index, found 'a'");
  EXPECT_EQ(error_of("v 0 0 0\nf 1 1/x 1\n"), "m.obj:2: face vertex '1/x' is not v, v/vt, v//vn or v/vt/vn");
  EXPECT_EQ(error_of("v 0 0 0\nf 1 1/ 1\n"), "m.obj:2: face vertex '1/' is not v, v/vt, v//vn or v/vt/vn");
}

TEST(ReadObjErrors, NanAndInfinityCoordinates) {
  EXPECT_EQ(error_of("v 0 nan 0\n"), "m.obj:1: expected a finite number for the vertex's y, found 'nan'");
  EXPECT_EQ(error_of("# c\nv 0 0 inf\n"), "m.obj:2: expected a finite number for the vertex's z, found 'inf'");
  EXPECT_EQ(error_of("v 1e999 0 0\n"), "m.obj:1: expected a finite number for the vertex's x, found '1e999'");
}

TEST(ReadObjErrors, MessagesShowControlBytesEscapedAndLongTokensCut) {
  EXPECT_EQ(error_of("v 0 a\x01 0\n"), "m.obj:1: expected a finite number for the vertex's y, found 'a\\x01'");
  EXPECT_EQ(error_of("v 0 0 " + std::string(100, '9') + "x\n"),
            "m.obj:1: expected a finite number for the vertex's z, found '" + std::string(40, '9') + "...'");
}

// Bytes from 0x80 up are escaped too, so that a message is plain ASCII whatever the file holds (the cut
// after 40 bytes could split a UTF-8 character).
TEST(ReadObjErrors, MessagesShowHighBytesEscaped) {
  EXPECT_EQ(error_of("v 0 \xc3\xa9t\xc3\xa9 0\n"), "m.obj:1: expected a finite number for the vertex's y, found "
                                                    "'\\xc3\\xa9t\\xc3\\xa9'");
  EXPECT_EQ(error_of("v 0 1 0\nv 0 \xe9t\xe9 0\n"), "m.obj:2: not a text OBJ file (byte 12 is 0xe9)");
}

// Binary bytes under an .obj name read as unknown statements and so as no faces; the message says instead
// that the file is not text, naming the first byte that is not, on its line.
TEST(ReadObjErrors, BinaryGarbageIsNotTextAtItsLine) {
  EXPECT_EQ(error_of("\x89PNG\r\n\x1a\n"), "m.obj:1: not a text OBJ file (byte 0 is 0x89)");
  EXPECT_EQ(error_of(std::string("# a\n# b\nx\0y\n", 12)), "m.obj:3: not a text OBJ file (byte 9 is 0x00)");
  // A multi-byte character cut by the end of the file is not text; one that is whole is.
  EXPECT_EQ(error_of("#\xe2\x82"), "m.obj:1: not a text OBJ file (byte 1 is 0xe2)");
  EXPECT_EQ(error_of("#\xe2\x82\xac"), "m.obj: the file contains no faces");
}

// Old exporters write Latin-1 comments and names: a file that reads is never refused for them, and an
// error after such a byte is reported as itself.
TEST(ReadObj, Latin1CommentDoesNotStopAFileFromReading) {
  const std::string latin1 = "# export\xe9 par un outil\n";
  EXPECT_EQ(read(latin1 + "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").soup.triangles.size(), 1U);
  EXPECT_EQ(error_of(latin1 + "v 0 0 0\nv 1 0 0\nf 1 2 3\n"), "m.obj:4: face refers to vertex 3 but the file has 2 vertices");
}

TEST(ReadObjErrors, WrongNumberOfVertexValues) {
  EXPECT_EQ(error_of("v 0 0\n"), "m.obj:1: vertex has 2 coordinates; 'v' needs x y z");
  EXPECT_EQ(error_of("v 0 0 0 1 1\n"), "m.obj:1: vertex has 5 numbers; 'v' takes x y z, x y z w or x y z r g b");
  EXPECT_EQ(error_of("v 0 0 0 1 1 1 1 1\n"),
            "m.obj:1: vertex has more than 7 numbers; 'v' takes x y z, x y z w or x y z r g b");
}

TEST(ReadObjErrors, ColourOutsideZeroToOne) {
  EXPECT_EQ(error_of("v 0 0 0 255 0 0\n"), "m.obj:1: vertex colour '255' is outside 0..1");
}

TEST(ReadObjErrors, FaceWithFewerThanThreeVertices) {
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nf 1 2\n"), "m.obj:3: face has 2 vertices; a face needs at least 3");
  EXPECT_EQ(error_of("v 0 0 0\nf\n"), "m.obj:2: face has 0 vertices; a face needs at least 3");
}

TEST(ReadObjErrors, PolygonThatCannotBeTriangulated) {
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3 4\n"),
            "m.obj:5: face with 4 vertices cannot be triangulated: it is degenerate or overlaps itself");
}

TEST(ReadObjErrors, NoFaces) {
  EXPECT_EQ(error_of("v 0 0 0\n# nothing else\n"), "m.obj: the file contains no faces");
  EXPECT_EQ(error_of(""), "m.obj: the file contains no faces");
}

TEST(ReadObjErrors, MoreFacesThanTheLimit) {
  ReadOptions options;
  options.max_faces = 1;
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n", options),
            "m.obj:5: the mesh has more faces than the face limit of 1");
  EXPECT_EQ(error_of(std::string(kSquareVertices) + "f 1 2 3 4\n", options),
            "m.obj:5: splitting polygons into triangles gives more than the face limit of 1");
}

}  // namespace
}  // namespace mesh567
