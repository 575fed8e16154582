#include "verify/support/brute_force_counts.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace mesh567::verify {

namespace {

// Each face's component label: the smallest face index reachable through shared vertices, found by
// sweeping until nothing changes.
std::vector<std::size_t> face_labels(const TriangleSoup& soup) {
  std::vector<std::size_t> face_label(soup.triangles.size());
  for (std::size_t f = 0; f < face_label.size(); ++f) face_label[f] = f;
  std::vector<std::size_t> vertex_label(soup.positions.size(), soup.triangles.size());
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
      std::size_t label = face_label[f];
      for (const VertexIndex v : soup.triangles[f]) label = std::min(label, vertex_label[v]);
      if (label != face_label[f]) changed = true;
      face_label[f] = label;
      for (const VertexIndex v : soup.triangles[f]) {
        if (vertex_label[v] != label) changed = true;
        vertex_label[v] = std::min(vertex_label[v], label);
      }
    }
  }
  return face_label;
}

}  // namespace

BruteForceCounts brute_force_counts(const TriangleSoup& soup) {
  BruteForceCounts counts;
  const std::vector<std::size_t> label = face_labels(soup);
  std::map<std::size_t, std::set<VertexIndex>> component_vertices;
  std::map<std::size_t, std::set<std::pair<VertexIndex, VertexIndex>>> component_edges;
  std::map<std::size_t, long> component_faces;
  std::vector<std::set<VertexIndex>> neighbours(soup.positions.size());
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    for (std::size_t c = 0; c < 3; ++c) {
      const VertexIndex a = t[c];
      const VertexIndex b = t[(c + 1) % 3];
      component_vertices[label[f]].insert(a);
      component_edges[label[f]].insert({std::min(a, b), std::max(a, b)});
      neighbours[a].insert(b);
      neighbours[b].insert(a);
    }
    ++component_faces[label[f]];
  }
  for (const auto& [l, vertices] : component_vertices) {
    BruteForceComponent component;
    component.vertices = static_cast<long>(vertices.size());
    component.edges = static_cast<long>(component_edges[l].size());
    component.faces = component_faces[l];
    counts.referenced_vertices += component.vertices;
    counts.edges += component.edges;
    counts.faces += component.faces;
    counts.components.push_back(component);
  }
  for (const auto& n : neighbours) {
    if (!n.empty()) ++counts.valence_histogram[static_cast<int>(n.size())];
  }
  return counts;
}

bool brute_force_is_closed_oriented_manifold(const TriangleSoup& soup) {
  std::map<std::pair<VertexIndex, VertexIndex>, std::vector<std::size_t>> faces_on;
  std::set<std::set<VertexIndex>> vertex_sets;
  std::vector<std::vector<std::size_t>> faces_at(soup.positions.size());
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    for (const VertexIndex v : t) {
      if (v >= soup.positions.size()) return false;
    }
    const std::set<VertexIndex> vertices(t.begin(), t.end());
    if (vertices.size() != 3 || !vertex_sets.insert(vertices).second) return false;
    for (std::size_t c = 0; c < 3; ++c) {
      faces_on[{t[c], t[(c + 1) % 3]}].push_back(f);
      faces_at[t[c]].push_back(f);
    }
  }
  for (const auto& [edge, faces] : faces_on) {
    const auto twin = faces_on.find({edge.second, edge.first});
    if (faces.size() != 1 || twin == faces_on.end() || twin->second.size() != 1) return false;
  }
  for (std::size_t v = 0; v < faces_at.size(); ++v) {
    const std::vector<std::size_t>& around = faces_at[v];
    if (around.empty()) continue;
    if (around.size() < 3) return false;
    // Walk from one face to the next across the edge leaving v on the far side; one closed fan visits all.
    std::size_t steps = 0;
    std::size_t f = around.front();
    do {
      const Triangle& t = soup.triangles[f];
      const std::size_t c = static_cast<std::size_t>(std::find(t.begin(), t.end(), v) - t.begin());
      f = faces_on.at({static_cast<VertexIndex>(v), t[(c + 2) % 3]}).front();
      ++steps;
    } while (f != around.front() && steps <= around.size());
    if (steps != around.size()) return false;
  }
  return true;
}

std::vector<double> brute_force_component_volumes(const TriangleSoup& soup) {
  const std::vector<std::size_t> label = face_labels(soup);
  std::map<std::size_t, double> volume;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    const Vec3& a = soup.positions[t[0]];
    const Vec3& b = soup.positions[t[1]];
    const Vec3& c = soup.positions[t[2]];
    volume[label[f]] += dot(a, cross(b, c)) / 6.0;
  }
  std::vector<double> result;
  for (const auto& [l, v] : volume) result.push_back(v);
  return result;
}

}  // namespace mesh567::verify
