#include "core/generate/editable_mesh.hpp"

#include "core/generate/self_intersections.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace mesh567::generate {

namespace {

constexpr std::uint32_t kNoFace = std::numeric_limits<std::uint32_t>::max();
constexpr VertexIndex kNoVertex = std::numeric_limits<VertexIndex>::max();

Triangle rotated_to(const Triangle& t, VertexIndex v) {
  if (t[1] == v) return {t[1], t[2], t[0]};
  if (t[2] == v) return {t[2], t[0], t[1]};
  return t;
}

bool contains(const Triangle& t, VertexIndex v) { return t[0] == v || t[1] == v || t[2] == v; }

}  // namespace

EditableMesh::EditableMesh(const TriangleSoup& soup, EditLimits limits)
    : limits_(limits),
      positions_(soup.positions),
      vertex_alive_(soup.positions.size(), true),
      vertex_face_(soup.positions.size(), kNoFace),
      live_vertices_(soup.positions.size()) {
  for (const Triangle& t : soup.triangles) add_face(t);
  for (std::size_t v = 0; v < vertex_face_.size(); ++v) {
    if (vertex_face_[v] == kNoFace) throw std::logic_error("EditableMesh: vertex " + std::to_string(v) + " is unreferenced");
  }
  for (const auto& [k, f] : halfedge_face_) {
    const auto u = static_cast<VertexIndex>(k >> 32);
    const auto v = static_cast<VertexIndex>(k & 0xffffffffu);
    if (!halfedge_face_.contains(key(v, u))) {
      throw std::logic_error("EditableMesh: edge " + std::to_string(u) + "-" + std::to_string(v) + " is on the boundary");
    }
  }
}

std::uint32_t EditableMesh::random_face(std::mt19937_64& rng) const {
  // Tombstones stay below half of the slots (a collapse kills two faces, every other edit adds some), so
  // rejection sampling ends quickly.
  for (;;) {
    const auto f = static_cast<std::uint32_t>(rng() % faces_.size());
    if (alive_[f]) return f;
  }
}

std::pair<VertexIndex, VertexIndex> EditableMesh::edge_of(std::uint32_t f, int corner) const {
  const auto c = static_cast<std::size_t>(corner);
  return {faces_[f][c], faces_[f][(c + 1) % 3]};
}

std::uint32_t EditableMesh::face_of(VertexIndex u, VertexIndex v) const {
  const auto it = halfedge_face_.find(key(u, v));
  if (it == halfedge_face_.end()) {
    throw std::logic_error("EditableMesh: no face on directed edge " + std::to_string(u) + "->" + std::to_string(v));
  }
  return it->second;
}

bool EditableMesh::has_edge(VertexIndex u, VertexIndex v) const { return halfedge_face_.contains(key(u, v)); }

VertexIndex EditableMesh::apex(std::uint32_t f, VertexIndex u, VertexIndex v) const {
  for (const VertexIndex w : faces_[f]) {
    if (w != u && w != v) return w;
  }
  throw std::logic_error("EditableMesh: face without an apex");
}

std::vector<std::uint32_t> EditableMesh::faces_around(VertexIndex v) const {
  std::vector<std::uint32_t> result;
  const std::uint32_t start = vertex_face_[v];
  std::uint32_t current = start;
  do {
    result.push_back(current);
    if (result.size() > live_faces_) throw std::logic_error("EditableMesh: fan around a vertex does not close");
    const Triangle t = rotated_to(faces_[current], v);
    current = face_of(v, t[2]);
  } while (current != start);
  return result;
}

std::vector<VertexIndex> EditableMesh::one_ring(VertexIndex v) const {
  std::vector<VertexIndex> ring;
  for (const std::uint32_t f : faces_around(v)) ring.push_back(rotated_to(faces_[f], v)[1]);
  return ring;
}

Vec3 EditableMesh::normal_of(const Triangle& t) const {
  const Vec3& p0 = positions_[t[0]];
  return cross(positions_[t[1]] - p0, positions_[t[2]] - p0);
}

bool EditableMesh::acceptable(const std::array<Vec3, 3>& p, const Vec3& expected_normal) const {
  const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
  const double twice_area = norm(n);
  const double longest = std::max({squared_norm(p[1] - p[0]), squared_norm(p[2] - p[1]), squared_norm(p[0] - p[2])});
  if (!(twice_area > 0.0) || twice_area < limits_.min_quality * longest) return false;
  const double expected_length = norm(expected_normal);
  return expected_length > 0.0 && dot(n, expected_normal) >= limits_.min_normal_dot * twice_area * expected_length;
}

bool EditableMesh::can_split_edge(VertexIndex u, VertexIndex v) const {
  const std::uint32_t f1 = face_of(u, v);
  const std::uint32_t f2 = face_of(v, u);
  const VertexIndex a = apex(f1, u, v);
  const VertexIndex b = apex(f2, v, u);
  const Vec3 m = 0.5 * (positions_[u] + positions_[v]);
  const Vec3 n1 = normal_of(faces_[f1]);
  const Vec3 n2 = normal_of(faces_[f2]);
  const auto& p = positions_;
  if (!acceptable({p[u], m, p[a]}, n1) || !acceptable({m, p[v], p[a]}, n1) || !acceptable({p[v], m, p[b]}, n2) ||
      !acceptable({m, p[u], p[b]}, n2)) {
    return false;
  }
  const auto id = static_cast<VertexIndex>(positions_.size());
  return !spoils_surface({{u, id, a}, {id, v, a}, {v, id, b}, {id, u, b}}, {f1, f2}, id, m);
}

VertexIndex EditableMesh::split_edge(VertexIndex u, VertexIndex v) {
  if (!can_split_edge(u, v)) throw std::logic_error("EditableMesh: illegal edge split");
  const std::uint32_t f1 = face_of(u, v);
  const std::uint32_t f2 = face_of(v, u);
  const VertexIndex a = apex(f1, u, v);
  const VertexIndex b = apex(f2, v, u);
  const VertexIndex m = add_vertex(0.5 * (positions_[u] + positions_[v]));
  remove_face(f1);
  remove_face(f2);
  add_face({u, m, a});
  add_face({m, v, a});
  add_face({v, m, b});
  add_face({m, u, b});
  return m;
}

bool EditableMesh::can_split_face(std::uint32_t f) const {
  const Triangle& t = faces_[f];
  const auto& p = positions_;
  const Vec3 g = (p[t[0]] + p[t[1]] + p[t[2]]) / 3.0;
  const Vec3 n = normal_of(t);
  if (!acceptable({p[t[0]], p[t[1]], g}, n) || !acceptable({p[t[1]], p[t[2]], g}, n) ||
      !acceptable({p[t[2]], p[t[0]], g}, n)) {
    return false;
  }
  const auto id = static_cast<VertexIndex>(positions_.size());
  return !spoils_surface({{t[0], t[1], id}, {t[1], t[2], id}, {t[2], t[0], id}}, {f}, id, g);
}

VertexIndex EditableMesh::split_face(std::uint32_t f) {
  if (!can_split_face(f)) throw std::logic_error("EditableMesh: illegal face split");
  const Triangle t = faces_[f];
  const VertexIndex g = add_vertex((positions_[t[0]] + positions_[t[1]] + positions_[t[2]]) / 3.0);
  remove_face(f);
  add_face({t[0], t[1], g});
  add_face({t[1], t[2], g});
  add_face({t[2], t[0], g});
  return g;
}

bool EditableMesh::can_flip(VertexIndex u, VertexIndex v) const {
  const std::uint32_t f1 = face_of(u, v);
  const std::uint32_t f2 = face_of(v, u);
  const VertexIndex a = apex(f1, u, v);
  const VertexIndex b = apex(f2, v, u);
  if (a == b || has_edge(a, b)) return false;
  const Vec3 n1 = normal_of(faces_[f1]);
  const Vec3 n2 = normal_of(faces_[f2]);
  if (dot(n1, n2) < limits_.min_normal_dot * norm(n1) * norm(n2)) return false;
  const Vec3 n = n1 / norm(n1) + n2 / norm(n2);
  const auto& p = positions_;
  if (!acceptable({p[a], p[u], p[b]}, n) || !acceptable({p[b], p[v], p[a]}, n)) return false;
  return !spoils_surface({{a, u, b}, {b, v, a}}, {f1, f2}, kNoVertex, Vec3{});
}

void EditableMesh::flip(VertexIndex u, VertexIndex v) {
  if (!can_flip(u, v)) throw std::logic_error("EditableMesh: illegal flip");
  const std::uint32_t f1 = face_of(u, v);
  const std::uint32_t f2 = face_of(v, u);
  const VertexIndex a = apex(f1, u, v);
  const VertexIndex b = apex(f2, v, u);
  remove_face(f1);
  remove_face(f2);
  add_face({a, u, b});
  add_face({b, v, a});
}

bool EditableMesh::can_collapse(VertexIndex u, VertexIndex v, CollapsePlacement placement) const {
  if (u == v || !has_edge(u, v) || live_vertices_ <= 4) return false;
  const VertexIndex a = apex(face_of(u, v), u, v);
  const VertexIndex b = apex(face_of(v, u), v, u);
  std::vector<VertexIndex> ring_u = one_ring(u);
  std::vector<VertexIndex> ring_v = one_ring(v);
  std::sort(ring_u.begin(), ring_u.end());
  std::sort(ring_v.begin(), ring_v.end());
  std::vector<VertexIndex> common;
  std::set_intersection(ring_u.begin(), ring_u.end(), ring_v.begin(), ring_v.end(), std::back_inserter(common));
  if (common.size() != 2 || !std::binary_search(common.begin(), common.end(), a) ||
      !std::binary_search(common.begin(), common.end(), b)) {
    return false;
  }
  const Vec3 target = placement == CollapsePlacement::midpoint ? 0.5 * (positions_[u] + positions_[v]) : positions_[u];
  std::vector<Triangle> created;
  std::vector<std::uint32_t> replaced;
  for (const VertexIndex moved : {u, v}) {
    const VertexIndex other = moved == u ? v : u;
    for (const std::uint32_t f : faces_around(moved)) {
      replaced.push_back(f);
      const Triangle& t = faces_[f];
      if (contains(t, other)) continue;
      std::array<Vec3, 3> p{positions_[t[0]], positions_[t[1]], positions_[t[2]]};
      Triangle after = t;
      for (std::size_t c = 0; c < 3; ++c) {
        if (t[c] == moved) {
          p[c] = target;
          after[c] = u;
        }
      }
      if (!acceptable(p, normal_of(t))) return false;
      created.push_back(after);
    }
  }
  return !spoils_surface(created, std::move(replaced), u, target);
}

bool EditableMesh::spoils_surface(const std::vector<Triangle>& created, std::vector<std::uint32_t> replaced,
                               VertexIndex moved, const Vec3& moved_to) const {
  std::sort(replaced.begin(), replaced.end());
  const auto corners = [&](const Triangle& t) {
    std::array<Vec3, 3> p{};
    for (std::size_t c = 0; c < 3; ++c) p[c] = t[c] == moved ? moved_to : positions_[t[c]];
    return p;
  };
  struct Box {
    Vec3 low{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity()};
    Vec3 high = -low;
    void add(const Vec3& a) {
      low = {std::min(low.x, a.x), std::min(low.y, a.y), std::min(low.z, a.z)};
      high = {std::max(high.x, a.x), std::max(high.y, a.y), std::max(high.z, a.z)};
    }
    bool overlaps(const Box& o) const {
      return low.x <= o.high.x && o.low.x <= high.x && low.y <= o.high.y && o.low.y <= high.y && low.z <= o.high.z &&
             o.low.z <= high.z;
    }
  };
  const auto box_of = [](const std::array<Vec3, 3>& p) {
    Box box;
    for (const Vec3& a : p) box.add(a);
    return box;
  };
  std::vector<std::array<Vec3, 3>> created_corners;
  Box all;
  for (const Triangle& t : created) {
    created_corners.push_back(corners(t));
    for (const Vec3& a : created_corners.back()) all.add(a);
  }
  for (std::size_t i = 0; i < created.size(); ++i) {
    const Vec3 n = cross(created_corners[i][1] - created_corners[i][0], created_corners[i][2] - created_corners[i][0]);
    for (std::size_t c = 0; c < 3; ++c) {
      const VertexIndex x = created[i][c];
      const VertexIndex y = created[i][(c + 1) % 3];
      // The neighbour across x→y holds y→x: another new face, or else an existing one the edit keeps.
      std::array<Vec3, 3> neighbour{};
      const auto sibling = std::find_if(created.begin(), created.end(), [&](const Triangle& t) {
        for (std::size_t d = 0; d < 3; ++d) {
          if (t[d] == y && t[(d + 1) % 3] == x) return true;
        }
        return false;
      });
      if (sibling != created.end()) {
        neighbour = created_corners[static_cast<std::size_t>(sibling - created.begin())];
      } else {
        neighbour = corners(faces_[face_of(y, x)]);
      }
      const Vec3 m = cross(neighbour[1] - neighbour[0], neighbour[2] - neighbour[0]);
      if (dot(n, m) < limits_.min_crease_dot * norm(n) * norm(m)) return true;
    }
  }
  if (!limits_.keep_embedded) return false;
  for (std::size_t i = 0; i < created.size(); ++i) {
    for (std::size_t j = i + 1; j < created.size(); ++j) {
      if (triangles_cross(created_corners[i], created[i], created_corners[j], created[j])) return true;
    }
  }
  // One pass over the mesh against the box around the whole edit; only faces near it meet the new ones.
  for (std::uint32_t f = 0; f < faces_.size(); ++f) {
    if (!alive_[f]) continue;
    const std::array<Vec3, 3> q{positions_[faces_[f][0]], positions_[faces_[f][1]], positions_[faces_[f][2]]};
    const Box face_box = box_of(q);
    if (!face_box.overlaps(all) || std::binary_search(replaced.begin(), replaced.end(), f)) continue;
    for (std::size_t i = 0; i < created.size(); ++i) {
      if (face_box.overlaps(box_of(created_corners[i])) && triangles_cross(created_corners[i], created[i], q, faces_[f])) {
        return true;
      }
    }
  }
  return false;
}

void EditableMesh::collapse(VertexIndex u, VertexIndex v, CollapsePlacement placement) {
  if (!can_collapse(u, v, placement)) throw std::logic_error("EditableMesh: illegal collapse");
  if (placement == CollapsePlacement::midpoint) positions_[u] = 0.5 * (positions_[u] + positions_[v]);
  const std::vector<std::uint32_t> fan = faces_around(v);
  for (const std::uint32_t f : fan) remove_face(f);
  for (const std::uint32_t f : fan) {
    Triangle t = faces_[f];
    if (contains(t, u)) continue;
    for (VertexIndex& w : t) {
      if (w == v) w = u;
    }
    add_face(t);
  }
  vertex_alive_[v] = false;
  --live_vertices_;
}

TriangleSoup EditableMesh::to_soup() const {
  TriangleSoup soup;
  std::vector<VertexIndex> renumber(positions_.size(), 0);
  for (std::size_t v = 0; v < positions_.size(); ++v) {
    if (!vertex_alive_[v]) continue;
    renumber[v] = static_cast<VertexIndex>(soup.positions.size());
    soup.positions.push_back(positions_[v]);
  }
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    if (!alive_[f]) continue;
    const Triangle& t = faces_[f];
    soup.triangles.push_back({renumber[t[0]], renumber[t[1]], renumber[t[2]]});
  }
  return soup;
}

void EditableMesh::remove_face(std::uint32_t f) {
  const Triangle& t = faces_[f];
  for (std::size_t c = 0; c < 3; ++c) halfedge_face_.erase(key(t[c], t[(c + 1) % 3]));
  alive_[f] = false;
  --live_faces_;
}

std::uint32_t EditableMesh::add_face(const Triangle& t) {
  const auto f = static_cast<std::uint32_t>(faces_.size());
  for (std::size_t c = 0; c < 3; ++c) {
    const VertexIndex u = t[c];
    const VertexIndex v = t[(c + 1) % 3];
    if (u >= positions_.size() || u == v || !halfedge_face_.emplace(key(u, v), f).second) {
      throw std::logic_error("EditableMesh: directed edge " + std::to_string(u) + "->" + std::to_string(v) +
                             " is invalid or used twice");
    }
  }
  faces_.push_back(t);
  alive_.push_back(true);
  for (const VertexIndex w : t) vertex_face_[w] = f;
  ++live_faces_;
  return f;
}

VertexIndex EditableMesh::add_vertex(const Vec3& p) {
  positions_.push_back(p);
  vertex_alive_.push_back(true);
  vertex_face_.push_back(kNoFace);
  ++live_vertices_;
  return static_cast<VertexIndex>(positions_.size() - 1);
}

}  // namespace mesh567::generate
