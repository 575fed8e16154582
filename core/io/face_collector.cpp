#include "core/io/face_collector.hpp"

#include "core/input_error.hpp"
#include "core/io/triangulate_polygon.hpp"

namespace mesh567::io {

FaceCollector::FaceCollector(std::string file, Place place, std::uint32_t index_base)
    : file_(std::move(file)), place_(place), index_base_(index_base) {}

void FaceCollector::reserve(std::uint64_t faces, std::uint64_t corners) {
  starts_.reserve(static_cast<std::size_t>(faces));
  where_.reserve(static_cast<std::size_t>(faces));
  corners_.reserve(static_cast<std::size_t>(corners));
}

void FaceCollector::add(std::span<const VertexIndex> corners, std::uint64_t where) {
  starts_.push_back(corners_.size());
  where_.push_back(where);
  if (corners.size() < 3) {
    fail(starts_.size() - 1, "face has " + std::to_string(corners.size()) +
                                 (corners.size() == 1 ? " vertex" : " vertices") + "; a face needs at least 3");
  }
  corners_.insert(corners_.end(), corners.begin(), corners.end());
}

void FaceCollector::fail(std::size_t face, const std::string& message) const {
  InputLocation location{file_, std::nullopt, std::nullopt};
  if (place_ == Place::line) {
    location.line = where_[face];
  } else {
    location.byte_offset = where_[face];
  }
  throw InputError(location, message);
}

std::uint64_t FaceCollector::finish(TriangleSoup& soup, std::uint64_t max_triangles) const {
  const std::uint64_t vertex_count = soup.positions.size();
  std::uint64_t triangulated = 0;
  for (std::size_t face = 0; face < starts_.size(); ++face) {
    const std::size_t end = face + 1 < starts_.size() ? starts_[face + 1] : corners_.size();
    const std::span<const VertexIndex> corners(corners_.data() + starts_[face], end - starts_[face]);
    for (const VertexIndex corner : corners) {
      if (corner >= vertex_count) {
        fail(face, "face refers to vertex " + std::to_string(std::uint64_t{corner} + index_base_) +
                       " but the file has " + std::to_string(vertex_count) +
                       (vertex_count == 1 ? " vertex" : " vertices"));
      }
    }
    if (soup.triangles.size() + (corners.size() - 2) > max_triangles) {
      fail(face, "splitting polygons into triangles gives more than the face limit of " +
                     std::to_string(max_triangles));
    }
    if (corners.size() == 3) {
      soup.triangles.push_back({corners[0], corners[1], corners[2]});
      continue;
    }
    if (!triangulate_polygon(soup.positions, corners, soup.triangles)) {
      fail(face, "face with " + std::to_string(corners.size()) +
                     " vertices cannot be triangulated: it is degenerate or overlaps itself");
    }
    ++triangulated;
  }
  return triangulated;
}

}  // namespace mesh567::io
