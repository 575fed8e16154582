#include "optimized/low_valence.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/patterns/low_valence_patterns.hpp"
#include "core/phases/provenance.hpp"

namespace mesh567::optimized {
namespace {

using Host = std::array<Index, 3>;

class StarRefiner {
 public:
  StarRefiner(HalfEdgeMesh& mesh, LowValenceResult& result, std::size_t face_slots)
      : mesh_(mesh), result_(result), recorded_(face_slots, false) {
    hosts_.reserve(face_slots);
  }

  //! Applies `pattern` at v; returns the link x_0 .. x_n-1, the only old vertices whose valence changes.
  std::vector<Index> refine(Index v, const LowValencePattern& pattern) {
    const Index start = link_start(v, pattern.n);
    const auto n = static_cast<std::size_t>(pattern.n);
    std::vector<Index> local{v};
    std::vector<Host> sector_host;
    for (Index g = start; local.size() <= n; g = mesh_.rotate(g)) {
      local.push_back(mesh_.tip(g));
      sector_host.push_back(host(mesh_.face(g)));
    }
    for (const PatternPoint& point : pattern.points) local.push_back(add_point(local, sector_host, point));

    triangles_.clear();
    for (const auto& t : pattern.triangles) {
      triangles_.push_back({local[static_cast<std::size_t>(t[0])], local[static_cast<std::size_t>(t[1])],
                            local[static_cast<std::size_t>(t[2])]});
    }
    const std::vector<Index> faces = mesh_.replace_star(start, triangles_);
    if (hosts_.size() < mesh_.face_slots()) hosts_.resize(mesh_.face_slots());
    if (recorded_.size() < mesh_.face_slots()) recorded_.resize(mesh_.face_slots(), false);
    for (std::size_t t = 0; t < faces.size(); ++t) {
      hosts_[faces[t]] = sector_host[static_cast<std::size_t>(pattern.triangle_sector[t])];
      recorded_[faces[t]] = true;
    }
    return {local.begin() + 1, local.begin() + 1 + static_cast<std::ptrdiff_t>(n)};
  }

 private:
  // The host of face slot f (§1.4): recorded for a face a pattern made, else f is an input face, its own.
  Host host(Index f) const {
    if (recorded_[f]) return hosts_[f];
    const Index h = mesh_.face_halfedge(f);
    Host corners{mesh_.tail(h), mesh_.tip(h), mesh_.opposite(h)};
    std::sort(corners.begin(), corners.end());
    return corners;
  }

  // The outgoing half-edge to the vertex the pattern calls x_0 (ALGORITHM.md §1.3).
  Index link_start(Index v, int n) const {
    const Index first = mesh_.out(v);
    Index best = first;
    Index best_valence = mesh_.valence(mesh_.tip(first));
    for (Index g = mesh_.rotate(first); g != first; g = mesh_.rotate(g)) {
      const Index x = mesh_.tip(g);
      const Index b = mesh_.tip(best);
      bool better = false;
      if (n == 3) {
        better = x < b;
      } else {
        const Index valence = mesh_.valence(x);
        better = valence > best_valence || (valence == best_valence && x < b);
        if (better) best_valence = valence;
      }
      if (better) best = g;
    }
    return best;
  }

  Index add_point(const std::vector<Index>& local, const std::vector<Host>& sector_host, const PatternPoint& point) {
    const auto s = static_cast<std::size_t>(point.sector);
    const std::size_t n = sector_host.size();
    const Host& host = sector_host[s];
    const Provenance provenance = compose_provenance(host, point.bary, {local[0], local[1 + s], local[1 + (s + 1) % n]},
                                                     static_cast<Index>(result_.input_vertices), result_.provenance);
    const Index added = mesh_.add_vertex(
        provenance_position(provenance, mesh_.position(host[0]), mesh_.position(host[1]), mesh_.position(host[2])));
    result_.provenance.push_back(provenance);
    return added;
  }

  HalfEdgeMesh& mesh_;
  LowValenceResult& result_;
  // Hosts are recorded only for the faces patterns make (a few of the mesh's), so the input faces'
  // entries are never written or read.
  UninitializedVector<Host> hosts_;  // per face slot, valid where recorded_
  std::vector<bool> recorded_;
  std::vector<Triangle> triangles_;
};

}  // namespace

LowValenceResult remove_low_valence(HalfEdgeMesh& mesh) {
  if (mesh.live_vertices() != mesh.vertex_slots() || mesh.live_faces() != mesh.face_slots()) {
    throw std::invalid_argument("remove_low_valence: mesh has tombstones");
  }
  LowValenceResult result;
  result.input_vertices = mesh.vertex_slots();
  // Valences of the vertices still to visit; a pattern changes only its centre's and link's.
  std::vector<Index> valence = mesh.valences();
  const LowValencePattern& pattern3 = valence3_pattern();
  const LowValencePattern& pattern4 = valence4_pattern();
  // Valences never decrease (§1.3), so at most the vertices of valence 3 or 4 now get a pattern: room
  // for all of them, so that the arrays are not copied as they grow. A pattern with k new points and t
  // triangles over a star of n faces adds k vertices, t - n faces and, Euler's formula being kept, k + t - n
  // edges.
  std::size_t vertices = 0;
  std::size_t faces = 0;
  for (Index i = 0; i < result.input_vertices; ++i) {
    if (valence[i] != 3 && valence[i] != 4) continue;
    const LowValencePattern& pattern = valence[i] == 3 ? pattern3 : pattern4;
    vertices += pattern.points.size();
    faces += pattern.triangles.size() - static_cast<std::size_t>(pattern.n);
  }
  mesh.reserve_more(vertices, vertices + faces, faces);
  result.provenance.reserve(vertices);
  StarRefiner refiner(mesh, result, mesh.face_slots() + faces);
  for (Index i = 0; i < result.input_vertices; ++i) {
    if (valence[i] != 3 && valence[i] != 4) continue;
    const bool three = valence[i] == 3;
    const std::vector<Index> link = refiner.refine(i, three ? pattern3 : pattern4);
    ++(three ? result.valence3_replaced : result.valence4_replaced);
    for (const Index x : link) {
      if (x < result.input_vertices) valence[x] = mesh.valence(x);
    }
  }
  result.faces_after = mesh.live_faces();
  return result;
}

}  // namespace mesh567::optimized
