#pragma once
//! A software rasteriser of our own for pictures of meshes: orthographic view, z-buffer, flat shading by a
//! headlight, optional edge lines. Single-threaded and free of data-dependent tie-breaking by timing, so
//! the same input gives the same pixels on every run.

#include <vector>

#include "core/render/image.hpp"
#include "core/triangle_soup.hpp"

namespace mesh567::render {

//! The colours painted on the surface: either one per vertex (a face's pixel takes the colour of the
//! corner it is nearest to in barycentric terms, so every vertex shows as a patch of its own colour) or one
//! per face. Exactly one of the two is non-empty.
struct SurfaceColours {
  std::vector<Rgb> per_vertex;
  std::vector<Rgb> per_face;
};

struct View {
  //! Degrees around the vertical (+y) axis; 0 looks from +z towards −z.
  double azimuth_deg = 30.0;
  //! Degrees above the horizontal plane; positive looks from above.
  double elevation_deg = 20.0;
};

struct RenderOptions {
  int width = 800;
  int height = 600;
  View view;
  //! Draw each face's edges as dark lines about a pixel wide (hidden ones stay hidden).
  bool edges = false;
  //! Scale the colour by the headlight's Lambert term (two-sided, with ambient); off gives the exact colours.
  bool shade = true;
  //! Share of the image's smaller side left empty around the mesh's projected bounding box.
  double margin = 0.05;
  //! Pixels at the image's left edge kept free of the mesh (for a legend), besides the margin.
  int inset_left = 0;
  Rgb background{255, 255, 255};
};

//! The screen frame of a view: where world point p lands (pixels, y down) and how near it is.
struct Projection {
  Vec3 right;
  Vec3 up;
  Vec3 towards_camera;
  double scale = 1.0;
  double offset_x = 0.0;
  double offset_y = 0.0;

  double screen_x(const Vec3& p) const { return offset_x + scale * dot(p, right); }
  double screen_y(const Vec3& p) const { return offset_y - scale * dot(p, up); }
  double depth(const Vec3& p) const { return dot(p, towards_camera); }
};

//! The projection that centres the referenced vertices' projected bounding box in the image less the left
//! inset and scales it to fill that less the margin (the whole mesh is in the picture). Precondition: some
//! face.
Projection frame(const TriangleSoup& soup, const RenderOptions& options);

//! Draws every face of `soup` (indices in range, finite positions; see require_measurable) in `colours`.
//! Throws std::invalid_argument when the colours do not match the soup, or the size is not 1..16384 on each
//! side. O(F + covered pixels).
Image rasterise(const TriangleSoup& soup, const SurfaceColours& colours, const RenderOptions& options);

}  // namespace mesh567::render
