// The PLY reader: the three encodings, property layouts, skipped elements and lists, colours, and every
// class of malformed header and body.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <string>

#include "core/input_error.hpp"
#include "core/io/read_mesh.hpp"
#include "verify/support/read_bytes.hpp"

namespace mesh567 {
namespace {

ReadReport read(std::string_view bytes, const ReadOptions& options = {}) {
  return verify::read_bytes(MeshFormat::ply, bytes, options);
}

std::string error_of(std::string_view bytes, const ReadOptions& options = {}) {
  return verify::read_error(MeshFormat::ply, bytes, options);
}

//! Appends the value's bytes in the requested order.
template <class T>
void put(std::string& out, T value, bool big_endian = false) {
  auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(value);
  if (big_endian != (std::endian::native == std::endian::big)) {
    std::reverse(bytes.begin(), bytes.end());
  }
  out.append(bytes.data(), bytes.size());
}

// The triangle (0,0,0) (1,0,0) (0,1,0):
//   2
//   | .
//   0 -- 1
const std::vector<Vec3> kTriangle = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};

TEST(ReadPly, Ascii) {
  const ReadReport report = read(
      "ply\nformat ascii 1.0\ncomment made by hand\nobj_info none\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(report.format, MeshFormat::ply);
  EXPECT_EQ(report.soup.positions, kTriangle);
  EXPECT_EQ(report.soup.triangles, (std::vector<Triangle>{{0, 1, 2}}));
  EXPECT_TRUE(report.soup.colors.empty());
}

//! A header and body with x y z in a shuffled order among other properties, an extra element with a list
//! before the faces, a face list named vertex_index with the given count and index types, and colours.
std::string shuffled_binary(bool big, const std::string& count_type, const std::string& index_type) {
  std::string text = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                     " 1.0\nelement vertex 3\nproperty double z\nproperty uchar red\nproperty short extra\n"
                     "property uchar green\nproperty float x\nproperty list uchar float stuff\nproperty uchar blue\n"
                     "property double y\nelement edge 2\nproperty list int int ends\nproperty uchar flag\n"
                     "element face 1\nproperty int before\nproperty list " + count_type + " " + index_type +
                     " vertex_index\nproperty float after\nend_header\n";
  for (std::size_t i = 0; i < 3; ++i) {
    put(text, kTriangle[i].z, big);
    put(text, static_cast<std::uint8_t>(10 * i), big);
    put(text, std::int16_t{-7}, big);
    put(text, static_cast<std::uint8_t>(20 * i), big);
    put(text, static_cast<float>(kTriangle[i].x), big);
    put(text, std::uint8_t{2}, big);
    put(text, 1.5F, big);
    put(text, 2.5F, big);
    put(text, static_cast<std::uint8_t>(30 * i), big);
    put(text, kTriangle[i].y, big);
  }
  for (int edge = 0; edge < 2; ++edge) {
    put(text, std::int32_t{2}, big);
    put(text, std::int32_t{0}, big);
    put(text, std::int32_t{1}, big);
    put(text, std::uint8_t{1}, big);
  }
  put(text, std::int32_t{42}, big);
  const auto put_count = [&](int value) {
    if (count_type == "uchar") put(text, static_cast<std::uint8_t>(value), big);
    if (count_type == "char") put(text, static_cast<std::int8_t>(value), big);
    if (count_type == "ushort") put(text, static_cast<std::uint16_t>(value), big);
    if (count_type == "short") put(text, static_cast<std::int16_t>(value), big);
    if (count_type == "uint") put(text, static_cast<std::uint32_t>(value), big);
    if (count_type == "int") put(text, static_cast<std::int32_t>(value), big);
  };
  put_count(3);
  for (int corner : {0, 1, 2}) {
    if (index_type == "uchar") put(text, static_cast<std::uint8_t>(corner), big);
    if (index_type == "short") put(text, static_cast<std::int16_t>(corner), big);
    if (index_type == "uint") put(text, static_cast<std::uint32_t>(corner), big);
    if (index_type == "int") put(text, static_cast<std::int32_t>(corner), big);
  }
  put(text, 0.25F, big);
  return text;
}

TEST(ReadPly, BinaryBothByteOrdersAnyPropertyOrderSkippedElementsAndLists) {
  for (const bool big : {false, true}) {
    for (const char* count_type : {"uchar", "char", "ushort", "short", "uint", "int"}) {
      for (const char* index_type : {"uchar", "short", "uint", "int"}) {
        SCOPED_TRACE(std::string(big ? "big " : "little ") + count_type + " " + index_type);
        const ReadReport report = read(shuffled_binary(big, count_type, index_type));
        EXPECT_EQ(report.soup.positions, kTriangle);
        EXPECT_EQ(report.soup.triangles, (std::vector<Triangle>{{0, 1, 2}}));
        EXPECT_EQ(report.soup.colors, (std::vector<Rgb>{{0, 0, 0}, {10, 20, 30}, {20, 40, 60}}));
      }
    }
  }
}

TEST(ReadPly, FaceElementBeforeVertexElementAndPolygons) {
  const ReadReport report = read(
      "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar uint vertex_indices\nelement vertex 4\n"
      "property double x\nproperty double y\nproperty double z\nend_header\n4 0 1 2 3\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n");
  EXPECT_EQ(report.polygons_triangulated, 1U);
  EXPECT_EQ(report.soup.triangles.size(), 2U);
}

TEST(ReadPly, ColoursOnlyForThreeUcharChannels) {
  const ReadReport report = read(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property float red\nproperty float green\nproperty float blue\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n0 0 0 1 1 1\n1 0 0 1 1 1\n0 1 0 1 1 1\n3 0 1 2\n");
  EXPECT_TRUE(report.soup.colors.empty());
}

TEST(ReadPly, CrlfHeader) {
  EXPECT_EQ(read("ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
                 "property float z\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n"
                 "0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n")
                .soup.triangles.size(),
            1U);
}

const std::string kAsciiHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(ReadPlyErrors, HeaderProblemsNameTheLine) {
  EXPECT_EQ(error_of("plx\n"), "m.ply:1: not a PLY file: the first line must be 'ply'");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 3\n"),
            "m.ply:3: file ends inside the header (no 'end_header' line)");
  EXPECT_EQ(error_of("ply\nformat binary 1.0\n"),
            "m.ply:2: unknown PLY format 'binary'; expected ascii, binary_little_endian or binary_big_endian");
  EXPECT_EQ(error_of("ply\nformat ascii 2.0\n"), "m.ply:2: unsupported PLY version '2.0'; only 1.0 is known");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nproperty float x\n"), "m.ply:3: a property must follow an 'element' line");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 3\nproperty quad x\n"),
            "m.ply:4: unknown property type 'quad'");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 3\nproperty list float int x\n"),
            "m.ply:4: list count type 'float' is not an integer type");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex -3\n"),
            "m.ply:3: expected 'element NAME COUNT' with a non-negative count");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nbogus\n"), "m.ply:3: unknown header line starting with 'bogus'");
  EXPECT_EQ(error_of("ply\nelement vertex 0\nend_header\n"), "m.ply:3: the header has no 'format' line");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nend_header\n"),
            "m.ply:3: element 'vertex' has no scalar property 'z'");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face 0\nproperty int vertex_indices\nend_header\n"),
            "m.ply:7: property 'vertex_indices' must be a list of integers");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face 0\nproperty list uchar int corners\nend_header\n"),
            "m.ply:7: element 'face' has no list property 'vertex_indices' (or 'vertex_index')");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n"),
            "m.ply:3: faces but no 'vertex' element");
}

TEST(ReadPlyErrors, CountsTooLargeForTheFileAreRejectedBeforeAllocating) {
  EXPECT_EQ(error_of("ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\n"
                     "property float y\nproperty float z\nend_header\n\x01\x02"),
            "m.ply:3: element 'vertex' declares 1000000000 entries, which with the elements before it need at least "
            "12000000000 bytes, but only 2 bytes follow the header");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face 1000\nproperty list uchar int vertex_indices\nend_header\n0 0 0 1 0 0 0 1 0\n"),
            "m.ply:7: element 'face' declares 1000 entries, which with the elements before it need at least "
            "8017 bytes, but only 18 bytes follow the header");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nproperty float y\n"
                     "property float z\nend_header\n"),
            "m.ply:3: 99999999999 vertices are more than 32-bit indices can address");
  ReadOptions options;
  options.max_faces = 0;
  EXPECT_EQ(error_of(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", options),
            "m.ply:7: the header declares 1 faces, more than the face limit of 0");
}

TEST(ReadPlyErrors, AsciiBodyProblemsNameTheLine) {
  EXPECT_EQ(error_of(kAsciiHeader + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
            "m.ply:11: expected a finite number for y of element 'vertex' entry 1 of 3, found 'nan'");
  EXPECT_EQ(error_of(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
            "m.ply:13: face refers to vertex 3 but the file has 3 vertices");
  EXPECT_EQ(error_of(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
            "m.ply:13: vertex index -1 in element 'face' entry 0 of 1 is out of range");
  EXPECT_EQ(error_of(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n2 0 1   \n"),
            "m.ply:13: face has 2 vertices; a face needs at least 3");
  EXPECT_EQ(error_of(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n256 0 1 2\n"),
            "m.ply:13: expected an integer of the declared type for the vertex count of element 'face' entry 0 of 1, "
            "found '256'");
  EXPECT_EQ(error_of(kAsciiHeader + "0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n\n"),
            "m.ply:14: file ends inside element 'face' entry 0 of 1");
}

std::string binary_triangle_header(std::uint64_t faces) {
  return "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
         "property float z\nelement face " + std::to_string(faces) + "\nproperty list uchar int vertex_indices\n"
         "end_header\n";
}

std::string binary_triangle_vertices(float y1 = 0.0F) {
  std::string body;
  for (const float v : {0.0F, 0.0F, 0.0F, 1.0F, y1, 0.0F, 0.0F, 1.0F, 0.0F}) {
    put(body, v);
  }
  return body;
}

TEST(ReadPlyErrors, BinaryBodyProblemsNameTheByte) {
  const std::string header = binary_triangle_header(1);
  const std::size_t body = header.size();
  std::string faces;
  put(faces, std::uint8_t{3});
  put(faces, std::int32_t{0});
  put(faces, std::int32_t{1});
  put(faces, std::int32_t{7});
  EXPECT_EQ(error_of(header + binary_triangle_vertices() + faces),
            "m.ply: byte " + std::to_string(body + 36) + ": face refers to vertex 7 but the file has 3 vertices");
  EXPECT_EQ(error_of(header + binary_triangle_vertices(std::numeric_limits<float>::quiet_NaN()) + faces),
            "m.ply: byte " + std::to_string(body + 16) + ": y of element 'vertex' entry 1 of 3 is not a finite number");
  std::string negative;
  put(negative, std::uint8_t{3});
  put(negative, std::int32_t{0});
  put(negative, std::int32_t{-2});
  put(negative, std::int32_t{1});
  EXPECT_EQ(error_of(header + binary_triangle_vertices() + negative),
            "m.ply: byte " + std::to_string(body + 45) + ": vertex index -2 in element 'face' entry 0 of 1 is out of range");
}

TEST(ReadPlyErrors, TruncatedBinary) {
  // Two faces declared, the second saying 4 corners but holding only 3: enough bytes for the declared-size
  // check (13 per face), too few for the body.
  const std::string header = binary_triangle_header(2);
  std::string faces;
  put(faces, std::uint8_t{3});
  put(faces, std::int32_t{0});
  put(faces, std::int32_t{1});
  put(faces, std::int32_t{2});
  put(faces, std::uint8_t{4});
  for (int i = 0; i < 3; ++i) {
    put(faces, std::int32_t{i});
  }
  const std::size_t at = header.size() + 36 + 13 + 1 + 12;
  EXPECT_EQ(error_of(header + binary_triangle_vertices() + faces),
            "m.ply: byte " + std::to_string(at) + ": file ends inside element 'face' entry 1 of 2");
}

// Skipping 10^18 property-less entries one by one would never finish: ctest's timeout catches that.
TEST(ReadPly, ElementWithoutPropertiesIsSkippedHoweverManyEntriesItDeclares) {
  const ReadReport report = read(
      "ply\nformat binary_little_endian 1.0\nelement nothing 1000000000000000000\n" +
      binary_triangle_header(1).substr(std::string("ply\nformat binary_little_endian 1.0\n").size()) +
      binary_triangle_vertices() + std::string("\x03\0\0\0\0\x01\0\0\0\x02\0\0\0", 13));
  EXPECT_EQ(report.soup.triangles.size(), 1U);
}

TEST(ReadPlyErrors, HugeListCountIsTruncationNotAnAllocation) {
  const std::string header = binary_triangle_header(1);
  std::string faces;
  put(faces, std::uint8_t{255});
  for (int i = 0; i < 3; ++i) {
    put(faces, std::int32_t{i});
  }
  EXPECT_EQ(error_of(header + binary_triangle_vertices() + faces),
            "m.ply: byte " + std::to_string(header.size() + 36 + 1 + 12) + ": file ends inside element 'face' entry 0 of 1");
  const std::string skipped_list =
      "ply\nformat binary_little_endian 1.0\nelement blob 1\nproperty list uint double data\nend_header\n";
  std::string body;
  put(body, std::uint32_t{0xFFFFFFFFU});
  EXPECT_EQ(error_of(skipped_list + body + std::string(8, '\0')),
            "m.ply: byte " + std::to_string(skipped_list.size() + 4) + ": file ends inside element 'blob' entry 0 of 1");
}

TEST(ReadPlyErrors, NoFaces) {
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n"),
            "m.ply: the file contains no faces");
}

}  // namespace
}  // namespace mesh567
