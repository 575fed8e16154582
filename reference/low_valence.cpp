#include "reference/low_valence.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/patterns/low_valence_patterns.hpp"
#include "core/phases/provenance.hpp"

namespace mesh567::reference {
namespace {

using VertexHandle = Mesh::VertexHandle;
using FaceHandle = Mesh::FaceHandle;
using Host = std::array<VertexIndex, 3>;

VertexIndex index(VertexHandle v) { return static_cast<VertexIndex>(v.idx()); }
VertexHandle handle(std::size_t i) { return VertexHandle(static_cast<int>(i)); }

void require_closed_manifold(const Mesh& mesh) {
  for (const auto v : mesh.all_vertices()) {
    if (mesh.status(v).deleted()) throw std::invalid_argument("remove_low_valence: mesh has deleted vertices");
    if (mesh.is_isolated(v)) throw std::invalid_argument("remove_low_valence: mesh has an isolated vertex");
  }
  for (const auto h : mesh.halfedges()) {
    if (mesh.is_boundary(h)) throw std::invalid_argument("remove_low_valence: mesh is not closed");
  }
}

class StarRefiner {
 public:
  StarRefiner(Mesh& mesh, LowValenceResult& result) : mesh_(mesh), result_(result) {
    mesh_.add_property(host_);
    for (const auto f : mesh_.faces()) {
      Host host{};
      std::size_t k = 0;
      for (const auto v : mesh_.fv_range(f)) host[k++] = index(v);
      std::sort(host.begin(), host.end());
      mesh_.property(host_, f) = host;
    }
  }
  ~StarRefiner() { mesh_.remove_property(host_); }
  StarRefiner(const StarRefiner&) = delete;
  StarRefiner& operator=(const StarRefiner&) = delete;

  void refine(VertexHandle v, const LowValencePattern& pattern) {
    const std::vector<VertexHandle> link = oriented_link(v, pattern.n);
    std::vector<FaceHandle> sectors;
    for (const VertexHandle x : link) sectors.push_back(mesh_.face_handle(mesh_.find_halfedge(v, x)));

    std::vector<VertexHandle> local{v};
    local.insert(local.end(), link.begin(), link.end());
    for (const PatternPoint& point : pattern.points) local.push_back(add_point(local, sectors, point));

    for (const FaceHandle f : sectors) mesh_.delete_face(f, false);
    for (const int t : pattern.insertion_order) {
      const auto& tri = pattern.triangles[static_cast<std::size_t>(t)];
      const FaceHandle f = mesh_.add_face(local[static_cast<std::size_t>(tri[0])],
                                          local[static_cast<std::size_t>(tri[1])],
                                          local[static_cast<std::size_t>(tri[2])]);
      if (!f.is_valid()) throw std::logic_error("pattern " + pattern.name + " cannot be inserted");
      const auto sector = static_cast<std::size_t>(pattern.triangle_sector[static_cast<std::size_t>(t)]);
      mesh_.property(host_, f) = mesh_.property(host_, sectors[sector]);
    }
  }

 private:
  // The link in orientation order (each (v, x_i, x_{i+1}) is a face), starting at the vertex the
  // pattern calls x_0 (ALGORITHM.md §1.3).
  std::vector<VertexHandle> oriented_link(VertexHandle v, int n) const {
    std::vector<VertexHandle> ring;
    for (const auto h : mesh_.voh_range(v)) ring.push_back(mesh_.to_vertex_handle(h));
    VertexHandle first = ring.front();
    for (const VertexHandle x : ring) {
      const bool better = n == 3 ? index(x) < index(first)
                                 : (mesh_.valence(x) > mesh_.valence(first) ||
                                    (mesh_.valence(x) == mesh_.valence(first) && index(x) < index(first)));
      if (better) first = x;
    }
    std::vector<VertexHandle> link{first};
    while (link.size() < static_cast<std::size_t>(n)) {
      const auto h = mesh_.find_halfedge(v, link.back());
      link.push_back(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h)));
    }
    return link;
  }

  VertexHandle add_point(const std::vector<VertexHandle>& local, const std::vector<FaceHandle>& sectors,
                         const PatternPoint& point) {
    const auto s = static_cast<std::size_t>(point.sector);
    const Host& host = mesh_.property(host_, sectors[s]);
    const std::array<VertexIndex, 3> corners{index(local[0]), index(local[1 + s]),
                                             index(local[1 + (s + 1) % sectors.size()])};
    const Provenance provenance = compose_provenance(host, point.bary, corners,
                                                     static_cast<VertexIndex>(result_.input_vertices), result_.provenance);
    const auto at = [&](std::size_t k) { return to_vec3(mesh_.point(handle(host[k]))); };
    const VertexHandle added = mesh_.add_vertex(to_point(provenance_position(provenance, at(0), at(1), at(2))));
    result_.provenance.push_back(provenance);
    return added;
  }

  Mesh& mesh_;
  LowValenceResult& result_;
  OpenMesh::FPropHandleT<Host> host_;
};

}  // namespace

LowValenceResult remove_low_valence(Mesh& mesh) {
  require_closed_manifold(mesh);
  LowValenceResult result;
  result.input_vertices = mesh.n_vertices();
  {
    StarRefiner refiner(mesh, result);
    for (std::size_t i = 0; i < result.input_vertices; ++i) {
      const auto valence = mesh.valence(handle(i));
      if (valence == 3) {
        refiner.refine(handle(i), valence3_pattern());
        ++result.valence3_replaced;
      } else if (valence == 4) {
        refiner.refine(handle(i), valence4_pattern());
        ++result.valence4_replaced;
      }
    }
  }
  for (const auto f : mesh.faces()) {
    static_cast<void>(f);
    ++result.faces_after;
  }
  return result;
}

}  // namespace mesh567::reference
