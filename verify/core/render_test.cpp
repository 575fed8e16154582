// The rasteriser draws what is there, where it should be, in the colours it promises, the same every time.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "core/generate/generate_mesh.hpp"
#include "core/render/rasterise.hpp"
#include "core/render/render_mesh.hpp"
#include "core/render/surface_colouring.hpp"
#include "core/render/write_png.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::render {
namespace {

std::tuple<int, int, int> key(Rgb c) { return {c.r, c.g, c.b}; }

std::size_t covered(const Image& image, Rgb background) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) n += image.at(x, y) == background ? 0u : 1u;
  }
  return n;
}

TEST(Render, SameMeshSameBytes) {
  const TriangleSoup soup =
      generate::generate_mesh({.family = generate::Family::random, .genus = 2, .faces = 3000, .seed = 9});
  PictureOptions options;
  options.render.edges = true;
  EXPECT_EQ(encode_png(render_mesh(soup, options)), encode_png(render_mesh(soup, options)));
}

// The octahedron seen along z is the square |x| + |y| <= 1: half of its 2 x 2 bounding box. In a 200 x 200
// picture with a 5% margin the box spans 180 pixels, so the square covers 2 * 90² = 16200 of 40000 pixels.
TEST(Render, OctahedronAlongAnAxisCoversTheExpectedShare) {
  const TriangleSoup soup = verify::octahedron();
  RenderOptions options;
  options.width = 200;
  options.height = 200;
  options.view = {0.0, 0.0};
  const Image image = rasterise(soup, plain_colours(soup), options);
  // Pixels whose centre lies within half a pixel of the outline may go either way: at most half the
  // outline's length (4 · 90 · sqrt(2) ≈ 509 pixels) off.
  const double tolerance = 255.0;
  EXPECT_NEAR(static_cast<double>(covered(image, options.background)), 16200.0, tolerance);
  // Wider than tall: the height limits the scale, and the square stays 180 pixels across.
  options.width = 400;
  const Image wide = rasterise(soup, plain_colours(soup), options);
  EXPECT_NEAR(static_cast<double>(covered(wide, options.background)), 16200.0, tolerance);
}

// Every valence class of a convex-ish mesh shows from one of six views, in its exact colour (no shading), and
// no class the mesh lacks shows at all.
TEST(Render, EveryValencePresentAppearsInItsColourAndNoOther) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const TriangleSoup soup =
        generate::generate_mesh({.family = generate::Family::random, .genus = 0, .faces = 600, .seed = seed});
    const SurfaceColours colours = valence_colours(soup);
    const std::set<std::tuple<int, int, int>> present = [&] {
      std::set<std::tuple<int, int, int>> s;
      for (const Rgb& c : colours.per_vertex) s.insert(key(c));
      return s;
    }();
    std::set<std::tuple<int, int, int>> seen;
    RenderOptions options;
    options.shade = false;
    options.width = 600;
    options.height = 600;
    for (const View view : {View{0, 0}, View{90, 0}, View{180, 0}, View{270, 0}, View{0, 90}, View{0, -90}}) {
      options.view = view;
      const Image image = rasterise(soup, colours, options);
      for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
          if (image.at(x, y) != options.background) seen.insert(key(image.at(x, y)));
        }
      }
    }
    EXPECT_EQ(seen, present) << "seed " << seed;
    EXPECT_GE(present.size(), 3u) << "the test mesh should mix several valence classes";
  }
}

TEST(Render, ValenceLegendShowsEveryClassColour) {
  const TriangleSoup soup = verify::icosahedron();  // valence 5 only
  PictureOptions options;
  options.render.shade = false;
  const Image image = render_mesh(soup, options);
  std::set<std::tuple<int, int, int>> corner;
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 40; ++x) corner.insert(key(image.at(x, y)));
  }
  for (const ValenceClass& c : kValenceClasses) EXPECT_TRUE(corner.count(key(c.colour))) << c.label;
  options.legend = false;
  const Image bare = render_mesh(soup, options);
  std::set<std::tuple<int, int, int>> colours;
  for (int y = 0; y < bare.height; ++y) {
    for (int x = 0; x < bare.width; ++x) colours.insert(key(bare.at(x, y)));
  }
  EXPECT_EQ(colours,
            (std::set<std::tuple<int, int, int>>{key(options.render.background), key(kValenceClasses[1].colour)}));
}

TEST(Render, EdgesDarkenOnlyVisibleFaces) {
  const TriangleSoup soup = verify::octahedron();
  RenderOptions options;
  options.width = 200;
  options.height = 200;
  options.view = {0.0, 0.0};
  const Image plain = rasterise(soup, plain_colours(soup), options);
  options.edges = true;
  const Image lined = rasterise(soup, plain_colours(soup), options);
  EXPECT_EQ(covered(plain, options.background), covered(lined, options.background));
  // The front's diagonals x = 0 and y = 0 are drawn through the centre; the outline is an edge too.
  EXPECT_NE(lined.at(100, 60), plain.at(100, 60));
  EXPECT_EQ(lined.at(70, 70), plain.at(70, 70));
}

TEST(Render, RejectsMismatchedColoursAndSizes) {
  const TriangleSoup soup = verify::tetrahedron();
  RenderOptions options;
  EXPECT_THROW(rasterise(soup, SurfaceColours{}, options), std::invalid_argument);
  options.width = 0;
  EXPECT_THROW(rasterise(soup, plain_colours(soup), options), std::invalid_argument);
}

}  // namespace
}  // namespace mesh567::render
