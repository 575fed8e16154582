// Writing then reading gives back the very same soup, bit for bit, for every writable format.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/io/read_mesh.hpp"
#include "core/io/write_mesh.hpp"
#include "core/same_bits.hpp"

namespace mesh567 {
namespace {

rc::Gen<double> finite_double() {
  return rc::gen::oneOf(rc::gen::suchThat(rc::gen::arbitrary<double>(), [](double d) { return std::isfinite(d); }),
                        rc::gen::element(0.0, -0.0, 1e-310, -5e-324, 1.7976931348623157e308, 0.1, 1.0 / 3.0));
}

//! Any finite positions, any in-range triangles (degenerate ones too: the writers and readers must not
//! care), colours on or off.
TriangleSoup random_soup() {
  TriangleSoup soup;
  const auto vertices = *rc::gen::inRange<std::size_t>(1, 30);
  for (std::size_t i = 0; i < vertices; ++i) {
    soup.positions.push_back({*finite_double(), *finite_double(), *finite_double()});
  }
  const auto faces = *rc::gen::inRange<std::size_t>(1, 30);
  const auto index = rc::gen::inRange<VertexIndex>(0, static_cast<VertexIndex>(vertices));
  for (std::size_t f = 0; f < faces; ++f) {
    soup.triangles.push_back({*index, *index, *index});
  }
  if (*rc::gen::arbitrary<bool>()) {
    for (std::size_t i = 0; i < vertices; ++i) {
      soup.colors.push_back({*rc::gen::arbitrary<std::uint8_t>(), *rc::gen::arbitrary<std::uint8_t>(),
                             *rc::gen::arbitrary<std::uint8_t>()});
    }
  }
  return soup;
}

void check_round_trip(MeshFormat format) {
  const TriangleSoup soup = random_soup();
  const ReadReport back = read_mesh_from_bytes(write_mesh_to_bytes(soup, format), format, "round-trip");
  RC_ASSERT(back.format == format);
  RC_ASSERT(same_bits(back.soup, soup));
  RC_ASSERT(back.polygons_triangulated == 0U);
  RC_ASSERT(back.vertices_merged == 0U);
}

RC_GTEST_PROP(RoundTrip, Obj, ()) { check_round_trip(MeshFormat::obj); }
RC_GTEST_PROP(RoundTrip, Off, ()) { check_round_trip(MeshFormat::off); }
RC_GTEST_PROP(RoundTrip, Ply, ()) { check_round_trip(MeshFormat::ply); }

TEST(WriteMesh, StlIsNotWritable) {
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  soup.triangles = {{0, 1, 2}};
  EXPECT_THROW(write_mesh_to_bytes(soup, MeshFormat::stl), std::invalid_argument);
}

TEST(WriteMesh, RefusesSoupsItCouldNotReadBack) {
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, std::nan(""), 0}};
  soup.triangles = {{0, 1, 2}};
  EXPECT_THROW(write_mesh_to_bytes(soup, MeshFormat::obj), std::invalid_argument);
  soup.positions[2] = {0, 1, 0};
  soup.triangles = {{0, 1, 3}};
  EXPECT_THROW(write_mesh_to_bytes(soup, MeshFormat::off), std::invalid_argument);
  soup.triangles = {{0, 1, 2}};
  soup.colors = {{1, 2, 3}};
  EXPECT_THROW(write_mesh_to_bytes(soup, MeshFormat::ply), std::invalid_argument);
}

TEST(WriteMesh, TextIsTheShortestExactDecimal) {
  TriangleSoup soup;
  soup.positions = {{0.1, -0.0, 1e300}, {1, 0, 0}, {0, 1, 0}};
  soup.triangles = {{0, 1, 2}};
  EXPECT_EQ(write_mesh_to_bytes(soup, MeshFormat::obj), "# mesh567\nv 0.1 -0 1e+300\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(write_mesh_to_bytes(soup, MeshFormat::off), "OFF\n3 1 0\n0.1 -0 1e+300\n1 0 0\n0 1 0\n3 0 1 2\n");
}

}  // namespace
}  // namespace mesh567
