#pragma once
//! Enhancement's inverted-face test (ALGORITHM.md 5.4), answered as metrics::is_inverted answers it
//! against the input, but mostly without searching the whole input: one class for both implementations.

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/phases/input_surface.hpp"
#include "core/triangle_soup.hpp"
#include "core/vec3.hpp"

namespace mesh567 {

//! For an input vertex j, its *neighbourhood* is the input triangles with a corner among j and its
//! neighbours, and its *clearance* the distance from P_S(j) to the nearest other triangle. A point g with
//! e + d below the clearance (by a margin far above rounding), e = |g - P_S(j)| and d <= e its distance
//! to j's star, is nearer to that star than to any triangle outside the neighbourhood (those are at least
//! clearance - e away), so its nearest input triangle is in the neighbourhood. When a cone around the
//! neighbourhood's area vectors shows that the face's area vector has a positive dot product with every
//! one of them, the face is not inverted whichever of them is nearest; otherwise the nearest of them, found
//! as the whole input's nearest is, decides. Without a certificate the whole input is searched.
//! Neighbourhoods are built on first use (one search each) unless prepare() has built them; inverted() may
//! be called from several threads at once (a neighbourhood is built by the first that needs it, and the
//! others wait for it), and every answer is the same whoever built what.
class InversionCheck {
 public:
  //! `surface` must outlive this object.
  explicit InversionCheck(const InputSurface& surface);

  //! Builds the neighbourhoods of the input vertices in `vertices` (any order, repeats allowed) ahead of
  //! their first use: `for_each_range(n, body)` must call body(begin, end) over ranges that cover [0, n)
  //! once each, possibly concurrently (optimized/parallel_for.hpp); each neighbourhood is independent of
  //! the others. Changes no answer, only when the work is done. Not concurrently with inverted().
  template <typename ForEachRange>
  void prepare(std::span<const VertexIndex> vertices, const ForEachRange& for_each_range) {
    pending_.assign(vertices.begin(), vertices.end());
    std::sort(pending_.begin(), pending_.end());
    pending_.erase(std::unique(pending_.begin(), pending_.end()), pending_.end());
    for_each_range(pending_.size(), [this](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) neighbourhood(pending_[i]);
    });
  }

  //! Exactly metrics::is_inverted(surface.triangles(), p0, p1, p2) for the face with canonical corners
  //! p0, p1, p2; `hints` are input vertices near the face (its corners' correspondences), tried in order
  //! for a neighbourhood that decides it.
  bool inverted(const Vec3& p0, const Vec3& p1, const Vec3& p2, const std::array<VertexIndex, 3>& hints);

 private:
  // A neighbourhood's state: its fields are written by the one thread that moves it from kUnbuilt to
  // kBuilding, and read only once it is kBuilt.
  static constexpr std::uint8_t kUnbuilt = 0;
  static constexpr std::uint8_t kBuilding = 1;
  static constexpr std::uint8_t kBuilt = 2;
  struct Neighbourhood {
    std::atomic<std::uint8_t> state{kUnbuilt};
    double clearance = 0.0;
    // A cone that holds every nonzero area vector of the neighbourhood: a unit axis and bounds on the cosine
    // (from below) and the sine (from above) of their largest angle to it; no cone when cone_cosine <= 0.
    Vec3 axis;
    double cone_cosine = 0.0;
    double cone_sine = 1.0;
  };
  //! Inline for the built case: the guards ask for up to three per face.
  const Neighbourhood& neighbourhood(VertexIndex j) {
    Neighbourhood& n = near_[j];
    if (n.state.load(std::memory_order_acquire) != kBuilt) build_once(j, n);
    return n;
  }
  //! Builds n, j's neighbourhood, unless another thread is building it, then waits until it is built.
  void build_once(VertexIndex j, Neighbourhood& n) const;
  //! ring := j and its neighbours, ascending.
  void ring_of(VertexIndex j, std::vector<VertexIndex>& ring) const;
  //! Fills in n's fields, j's neighbourhood, writing nothing else; `ring` is scratch space.
  void build(VertexIndex j, Neighbourhood& n, std::vector<VertexIndex>& ring) const;
  void set_cone(Neighbourhood& n, std::span<const VertexIndex> ring) const;
  //! Calls visit(area vector) for the triangles of the stars of `ring` until it returns false.
  template <typename Visit>
  void for_each_area(std::span<const VertexIndex> ring, const Visit& visit) const;
  //! Whether the face's area vector certainly has a dot product > 0 with every area vector of `n`: one
  //! angle test instead of the loop, for a face well inside the cone's dual.
  static bool within_cone(const Neighbourhood& n, const Vec3& area);
  //! Whether the face with area vector `area` and centroid g is inverted against the triangle of j's
  //! neighbourhood nearest to g, ranked as TriangleBvh::nearest ranks them (which is the input's nearest
  //! when the certificate holds); nullopt when two triangles on the same three corners tie, as only the
  //! soup's order decides between them.
  std::optional<bool> inverted_by_nearest_in(VertexIndex j, const Vec3& g, const Vec3& area);

  const InputSurface& surface_;
  double margin_ = 0.0;
  std::vector<Neighbourhood> near_;
  std::vector<VertexIndex> pending_;
};

}  // namespace mesh567
