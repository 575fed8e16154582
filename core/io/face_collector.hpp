#pragma once
//! Faces as a reader meets them, kept with their place in the file until every vertex is known; then their
//! indices are checked and polygons triangulated, so that each error can still name the face's line or byte.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/triangle_soup.hpp"

namespace mesh567::io {

class FaceCollector {
 public:
  enum class Place { line, byte };

  //! `index_base` is added to an index when an error names it (1 for OBJ, whose indices start at 1).
  FaceCollector(std::string file, Place place, std::uint32_t index_base);

  void reserve(std::uint64_t faces, std::uint64_t corners);
  //! Records one face found at `where`. Throws InputError when it has fewer than 3 corners.
  void add(std::span<const VertexIndex> corners, std::uint64_t where);
  std::uint64_t size() const noexcept { return starts_.size(); }

  //! Checks every index against soup.positions and appends the triangles to soup.triangles, splitting
  //! polygons by triangulate_polygon. Returns how many polygons were split. Throws InputError naming the
  //! face for an index out of range, a polygon that cannot be triangulated, or more than `max_triangles`
  //! triangles. O(total corners) plus the triangulation's cost.
  std::uint64_t finish(TriangleSoup& soup, std::uint64_t max_triangles) const;

 private:
  [[noreturn]] void fail(std::size_t face, const std::string& message) const;

  std::string file_;
  Place place_;
  std::uint32_t index_base_;
  std::vector<VertexIndex> corners_;
  std::vector<std::size_t> starts_;
  std::vector<std::uint64_t> where_;
};

}  // namespace mesh567::io
