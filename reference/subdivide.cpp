#include "reference/subdivide.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/canonical_triangle.hpp"

namespace mesh567::reference {
namespace {

using VertexHandle = Mesh::VertexHandle;
using Edge = std::pair<VertexIndex, VertexIndex>;

Edge ordered(VertexIndex a, VertexIndex b) { return a < b ? Edge{a, b} : Edge{b, a}; }

VertexHandle handle(std::size_t i) { return VertexHandle(static_cast<int>(i)); }

void require_closed_manifold(const Mesh& mesh) {
  for (const auto v : mesh.all_vertices()) {
    if (mesh.status(v).deleted()) throw std::invalid_argument("subdivide_1_to_9: mesh has deleted vertices");
  }
  for (const auto h : mesh.halfedges()) {
    if (mesh.is_boundary(h)) throw std::invalid_argument("subdivide_1_to_9: mesh is not closed");
  }
}

// Each live face as its vertices rotated to start at the smallest index (orientation kept), sorted.
std::vector<Triangle> sorted_faces(const Mesh& mesh) {
  std::vector<Triangle> faces;
  for (const auto f : mesh.faces()) {
    Triangle t{};
    std::size_t k = 0;
    for (const auto v : mesh.fv_range(f)) t[k++] = static_cast<VertexIndex>(v.idx());
    faces.push_back(canonical(t));
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

// The point a third of the way from `near` to `far`, as ALGORITHM.md §2.2 writes it.
Vec3 third(const Vec3& near, const Vec3& far) {
  return {(2.0 * near.x + far.x) / 3.0, (2.0 * near.y + far.y) / 3.0, (2.0 * near.z + far.z) / 3.0};
}

}  // namespace

SubdivideResult subdivide_1_to_9(Mesh& mesh, const SubdivideOptions& options) {
  require_closed_manifold(mesh);
  SubdivideResult result;
  const bool needed = std::any_of(mesh.vertices().begin(), mesh.vertices().end(),
                                  [&](VertexHandle v) { return mesh.valence(v) > 7; });
  const std::vector<Triangle> faces = sorted_faces(mesh);
  if (!needed && !options.force) {
    result.faces_after = faces.size();
    return result;
  }

  std::vector<Edge> edges;
  for (const Triangle& t : faces) {
    for (std::size_t k = 0; k < 3; ++k) edges.push_back(ordered(t[k], t[(k + 1) % 3]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

  const std::size_t n = mesh.n_vertices();
  Mesh refined;
  refined.reserve(n + 2 * edges.size() + faces.size(), 3 * edges.size() + 9 * faces.size(), 9 * faces.size());
  std::vector<Vec3> p;
  for (std::size_t i = 0; i < n; ++i) p.push_back(to_vec3(mesh.point(handle(i))));
  for (const Vec3& q : p) refined.add_vertex(to_point(q));
  for (const auto& [a, b] : edges) {
    refined.add_vertex(to_point(third(p[a], p[b])));
    refined.add_vertex(to_point(third(p[b], p[a])));
  }
  for (const Triangle& t : faces) {
    const Vec3 &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    refined.add_vertex(to_point({(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0, (a.z + b.z + c.z) / 3.0}));
  }

  // The edge point of (from, to) one third of the way from `from`.
  const auto edge_point = [&](VertexIndex from, VertexIndex to) {
    const auto it = std::lower_bound(edges.begin(), edges.end(), ordered(from, to));
    const std::size_t e = static_cast<std::size_t>(it - edges.begin());
    return handle(n + 2 * e + (from < to ? 0 : 1));
  };
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const VertexIndex a = faces[f][0], b = faces[f][1], c = faces[f][2];
    const VertexHandle ab = edge_point(a, b), ba = edge_point(b, a);
    const VertexHandle bc = edge_point(b, c), cb = edge_point(c, b);
    const VertexHandle ca = edge_point(c, a), ac = edge_point(a, c);
    const VertexHandle m = handle(n + 2 * edges.size() + f);
    const std::array<std::array<VertexHandle, 3>, 9> nine{{{handle(a), ab, ac},
                                                           {ab, ba, m},
                                                           {ba, handle(b), bc},
                                                           {ab, m, ac},
                                                           {m, bc, cb},
                                                           {ac, m, ca},
                                                           {m, ba, bc},
                                                           {ca, cb, handle(c)},
                                                           {ca, m, cb}}};
    for (const auto& tri : nine) {
      if (!refined.add_face(tri[0], tri[1], tri[2]).is_valid()) {
        throw std::logic_error("subdivide_1_to_9: refined face rejected");
      }
    }
  }
  result.ran = true;
  result.vertices_added = 2 * edges.size() + faces.size();
  result.faces_after = 9 * faces.size();
  mesh = std::move(refined);
  return result;
}

}  // namespace mesh567::reference
