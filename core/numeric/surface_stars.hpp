#pragma once
//! A fixed reference surface seen from its vertices (ALGORITHM.md §0.3 "Surface stars"): what decimation
//! and enhancement project onto so that every vertex they move stays on the input surface. Every query is
//! defined by indices and positions only, so both implementations get the same bits from it.

#include <cstddef>
#include <span>
#include <vector>

#include "core/numeric/nearest_vertex.hpp"
#include "core/triangle_soup.hpp"
#include "core/vec3.hpp"

namespace mesh567::numeric {

class SurfaceStars {
 public:
  struct Projection {
    Vec3 point;
    double distance2 = 0.0;
  };
  struct Nearest {
    VertexIndex vertex = 0;
    double distance2 = 0.0;
  };

  //! Precondition: `surface` has at least one triangle and finite positions. O(n log n).
  explicit SurfaceStars(const TriangleSoup& surface);

  const std::vector<Vec3>& positions() const { return positions_; }

  //! The triangles incident to vertex j, canonical corners, ascending by sorted corner triple.
  //! Inline: the guards ask for them around every candidate.
  std::span<const Triangle> triangles(VertexIndex j) const {
    return {triangles_.data() + triangle_offset_[j], triangles_.data() + triangle_offset_[j + 1]};
  }
  //! j's neighbours on the surface, ascending.
  std::span<const VertexIndex> neighbours(VertexIndex j) const {
    return {neighbours_.data() + neighbour_offset_[j], neighbours_.data() + neighbour_offset_[j + 1]};
  }

  //! The closest point to q over j's triangles: the smallest squared distance, the earlier triangle on a tie.
  Projection project(const Vec3& q, VertexIndex j) const;

  //! Among j and its neighbours, the vertex nearest to p, the smaller index on a tie.
  Nearest nearest_in_star(VertexIndex j, const Vec3& p) const;

  //! Where decimation puts a merged vertex (ALGORITHM.md §4.3): q projected onto the star of ca and the
  //! star of cb, ca's winning a tie, and the vertex of those two stars nearest to the result (the smaller
  //! squared distance, then the smaller index) as its correspondence.
  struct Landing {
    Vec3 point;
    VertexIndex correspondence = 0;
  };
  Landing land(const Vec3& q, VertexIndex ca, VertexIndex cb) const;

  //! The nearest vertex to q among those some triangle uses (an unreferenced vertex has no star to
  //! project onto), the smaller index on a tie.
  VertexIndex nearest_star_vertex(const Vec3& q) const;

 private:
  //! project over those of j's triangles that do not have `avoided` as a corner.
  Projection project_avoiding(const Vec3& q, VertexIndex j, VertexIndex avoided) const;

  std::vector<Vec3> positions_;
  std::vector<std::size_t> triangle_offset_;
  std::vector<Triangle> triangles_;
  std::vector<std::size_t> neighbour_offset_;
  std::vector<VertexIndex> neighbours_;
  std::vector<VertexIndex> referenced_;
  NearestVertexGrid grid_;
};

}  // namespace mesh567::numeric
