#include "reference/openmesh_mesh.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/canonical_triangle.hpp"

namespace mesh567::reference {

Mesh to_openmesh(const TriangleSoup& soup) {
  Mesh mesh;
  mesh.reserve(soup.positions.size(), soup.triangles.size() * 3 / 2, soup.triangles.size());
  for (const Vec3& p : soup.positions) mesh.add_vertex(to_point(p));
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    const auto face = mesh.add_face(Mesh::VertexHandle(static_cast<int>(t[0])),
                                    Mesh::VertexHandle(static_cast<int>(t[1])),
                                    Mesh::VertexHandle(static_cast<int>(t[2])));
    if (!face.is_valid()) {
      throw std::invalid_argument("face " + std::to_string(f) + " cannot be added to a manifold mesh");
    }
  }
  return mesh;
}

TriangleSoup to_soup(const Mesh& mesh) {
  TriangleSoup soup;
  std::vector<VertexIndex> new_index(mesh.n_vertices(), 0);
  for (const auto v : mesh.vertices()) {
    new_index[static_cast<std::size_t>(v.idx())] = static_cast<VertexIndex>(soup.positions.size());
    soup.positions.push_back(to_vec3(mesh.point(v)));
  }
  for (const auto f : mesh.faces()) {
    Triangle t{};
    int i = 0;
    for (const auto v : mesh.fv_range(f)) t[static_cast<std::size_t>(i++)] = new_index[static_cast<std::size_t>(v.idx())];
    soup.triangles.push_back(canonical(t));
  }
  std::sort(soup.triangles.begin(), soup.triangles.end());
  return soup;
}

}  // namespace mesh567::reference
