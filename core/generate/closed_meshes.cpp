#include "core/generate/closed_meshes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/generate/editable_mesh.hpp"

namespace mesh567::generate {

namespace {

VertexIndex index(std::size_t i) { return static_cast<VertexIndex>(i); }

// Orients every face of a convex solid around the origin outward.
TriangleSoup oriented_outward(TriangleSoup soup) {
  for (Triangle& t : soup.triangles) {
    const Vec3& a = soup.positions[t[0]];
    const Vec3 n = cross(soup.positions[t[1]] - a, soup.positions[t[2]] - a);
    if (dot(n, a + soup.positions[t[1]] + soup.positions[t[2]]) < 0.0) std::swap(t[1], t[2]);
  }
  return soup;
}

// The convex hull faces of a vertex set whose faces are exactly the triples at mutual distance `edge`.
TriangleSoup solid_from_edge_length(std::vector<Vec3> positions, double edge) {
  TriangleSoup soup;
  const auto is_edge = [&](std::size_t i, std::size_t j) {
    return std::abs(norm(positions[i] - positions[j]) - edge) < 1e-9 * edge;
  };
  const std::size_t n = positions.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        if (is_edge(i, j) && is_edge(j, k) && is_edge(i, k)) soup.triangles.push_back({index(i), index(j), index(k)});
      }
    }
  }
  const double radius = norm(positions.front());
  for (Vec3& p : positions) p = p / radius;
  soup.positions = std::move(positions);
  return oriented_outward(std::move(soup));
}

Vec3 bbox_min(const TriangleSoup& s) {
  Vec3 m = s.positions.front();
  for (const Vec3& p : s.positions) m = {std::min(m.x, p.x), std::min(m.y, p.y), std::min(m.z, p.z)};
  return m;
}

Vec3 bbox_max(const TriangleSoup& s) {
  Vec3 m = s.positions.front();
  for (const Vec3& p : s.positions) m = {std::max(m.x, p.x), std::max(m.y, p.y), std::max(m.z, p.z)};
  return m;
}

}  // namespace

std::size_t draw(std::mt19937_64& rng, std::size_t bound) { return static_cast<std::size_t>(rng() % bound); }

TriangleSoup shuffled(const TriangleSoup& soup, std::mt19937_64& rng) {
  std::vector<VertexIndex> to_new(soup.positions.size());
  for (std::size_t i = 0; i < to_new.size(); ++i) to_new[i] = index(i);
  for (std::size_t i = to_new.size(); i > 1; --i) std::swap(to_new[i - 1], to_new[draw(rng, i)]);
  TriangleSoup result;
  result.positions.resize(soup.positions.size());
  for (std::size_t i = 0; i < to_new.size(); ++i) result.positions[to_new[i]] = soup.positions[i];
  result.triangles.reserve(soup.triangles.size());
  for (const Triangle& t : soup.triangles) {
    const std::size_t r = draw(rng, 3);
    result.triangles.push_back({to_new[t[r]], to_new[t[(r + 1) % 3]], to_new[t[(r + 2) % 3]]});
  }
  for (std::size_t i = result.triangles.size(); i > 1; --i) {
    std::swap(result.triangles[i - 1], result.triangles[draw(rng, i)]);
  }
  return result;
}

TriangleSoup randomly_edited(const TriangleSoup& base, int edits, std::mt19937_64& rng) {
  EditableMesh mesh(base);
  for (int i = 0; i < edits; ++i) {
    // Two draws as two statements: as arguments of one call their order would be the compiler's (g++ and
    // clang++ generated different meshes from one seed). This is the order g++ chose.
    const auto side = static_cast<int>(draw(rng, 3));
    const std::uint32_t face = mesh.random_face(rng);
    const auto [u, v] = mesh.edge_of(face, side);
    switch (draw(rng, 3)) {
      case 0:
        if (mesh.can_split_edge(u, v)) mesh.split_edge(u, v);
        break;
      case 1:
        if (mesh.can_flip(u, v)) mesh.flip(u, v);
        break;
      default:
        if (mesh.can_collapse(u, v, CollapsePlacement::midpoint)) mesh.collapse(u, v, CollapsePlacement::midpoint);
        break;
    }
  }
  return mesh.to_soup();
}

TriangleSoup base_surface(int genus, int level, bool variant) {
  if (genus == 0 && variant) return ellipsoid(1 + 2 * level);
  if (genus == 1 && variant) return torus(4 + 3 * level, 3 + 2 * level);
  return pretzel(genus, 1 + level / 2);
}

TriangleSoup with_low_valence_cluster(const TriangleSoup& base, int splits, std::mt19937_64& rng) {
  EditableMesh mesh(base, EditLimits{.min_quality = 1e-3, .min_normal_dot = 0.3});
  if (const std::uint32_t first = mesh.random_face(rng); mesh.can_split_face(first)) mesh.split_face(first);
  for (int i = 0; i < splits; ++i) {
    // The newest faces are the last slots: picking among them keeps the edits in one place.
    const std::uint32_t slots = mesh.face_slot_count();
    const std::uint32_t recent = slots - static_cast<std::uint32_t>(draw(rng, std::min<std::uint32_t>(slots, 12)));
    const std::uint32_t f = recent - 1;
    if (!mesh.face_alive(f)) continue;
    const auto [u, v] = mesh.edge_of(f, static_cast<int>(draw(rng, 3)));
    switch (draw(rng, 3)) {
      case 0:
        if (mesh.can_split_face(f)) mesh.split_face(f);
        break;
      case 1: {
        const std::uint32_t across = mesh.face_of(v, u);
        if (mesh.can_split_face(across)) mesh.split_face(across);
        break;
      }
      default:
        if (mesh.can_split_edge(u, v)) mesh.split_edge(u, v);
        break;
    }
  }
  return mesh.to_soup();
}

TriangleSoup with_high_valence_cluster(const TriangleSoup& base, int centres, int collapses, std::mt19937_64& rng) {
  EditableMesh mesh(base, EditLimits{.min_quality = 2e-3, .min_normal_dot = 0.3});
  std::vector<VertexIndex> chosen{mesh.face(mesh.random_face(rng))[0]};
  for (int attempt = 0; attempt < 10 * centres && chosen.size() < static_cast<std::size_t>(centres); ++attempt) {
    // A neighbour of a neighbour of an earlier centre: close, but not always adjacent.
    const std::vector<VertexIndex> ring = mesh.one_ring(chosen[draw(rng, chosen.size())]);
    const std::vector<VertexIndex> far_ring = mesh.one_ring(ring[draw(rng, ring.size())]);
    const VertexIndex candidate = far_ring[draw(rng, far_ring.size())];
    if (std::find(chosen.begin(), chosen.end(), candidate) == chosen.end()) chosen.push_back(candidate);
  }
  for (int i = 0; i < collapses; ++i) {
    const VertexIndex c = chosen[draw(rng, chosen.size())];
    const std::vector<VertexIndex> ring = mesh.one_ring(c);
    const VertexIndex v = ring[draw(rng, ring.size())];
    if (std::find(chosen.begin(), chosen.end(), v) != chosen.end()) continue;
    if (mesh.can_collapse(c, v, CollapsePlacement::keep_first)) mesh.collapse(c, v, CollapsePlacement::keep_first);
  }
  return mesh.to_soup();
}

TriangleSoup tetrahedron() {
  return solid_from_edge_length({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, 2.0 * std::numbers::sqrt2);
}

TriangleSoup octahedron() {
  return solid_from_edge_length({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                                std::numbers::sqrt2);
}

TriangleSoup icosahedron() {
  const double phi = std::numbers::phi;
  std::vector<Vec3> positions;
  for (const double s : {-1.0, 1.0}) {
    for (const double t : {-phi, phi}) {
      positions.push_back({0, s, t});
      positions.push_back({s, t, 0});
      positions.push_back({t, 0, s});
    }
  }
  return solid_from_edge_length(std::move(positions), 2.0);
}

TriangleSoup bipyramid(int apex_valence) {
  if (apex_valence < 3) throw std::invalid_argument("bipyramid: apex valence below 3");
  const auto k = static_cast<std::size_t>(apex_valence);
  TriangleSoup soup;
  for (std::size_t i = 0; i < k; ++i) {
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(k);
    soup.positions.push_back({std::cos(angle), std::sin(angle), 0.0});
  }
  soup.positions.push_back({0, 0, 1});
  soup.positions.push_back({0, 0, -1});
  const VertexIndex top = index(k);
  const VertexIndex bottom = index(k + 1);
  for (std::size_t i = 0; i < k; ++i) {
    const VertexIndex a = index(i);
    const VertexIndex b = index((i + 1) % k);
    soup.triangles.push_back({top, a, b});
    soup.triangles.push_back({bottom, b, a});
  }
  return soup;
}

TriangleSoup ellipsoid(int subdivisions) {
  if (subdivisions < 1) throw std::invalid_argument("ellipsoid: subdivisions below 1");
  const int n = subdivisions;
  // Octahedron lattice: the integer points with |x| + |y| + |z| = n; distinct points are distinct
  // directions, so the projection keeps every vertex apart.
  TriangleSoup soup;
  std::map<std::array<int, 3>, VertexIndex> vertex_of;
  const auto vertex = [&](int x, int y, int z) {
    const auto [it, inserted] = vertex_of.try_emplace({x, y, z}, index(soup.positions.size()));
    if (inserted) {
      const Vec3 p{static_cast<double>(x), static_cast<double>(y), static_cast<double>(z)};
      const Vec3 d = p / norm(p);
      soup.positions.push_back({d.x, 0.8 * d.y, 0.6 * d.z});
    }
    return it->second;
  };
  for (const int sx : {-1, 1}) {
    for (const int sy : {-1, 1}) {
      for (const int sz : {-1, 1}) {
        const auto at = [&](int a, int b) { return vertex(sx * a, sy * b, sz * (n - a - b)); };
        const bool mirrored = sx * sy * sz < 0;
        const auto add = [&](VertexIndex p, VertexIndex q, VertexIndex r) {
          soup.triangles.push_back(mirrored ? Triangle{p, r, q} : Triangle{p, q, r});
        };
        for (int a = 0; a < n; ++a) {
          for (int b = 0; a + b < n; ++b) {
            add(at(a, b), at(a + 1, b), at(a, b + 1));
            if (a + b + 2 <= n) add(at(a + 1, b), at(a + 1, b + 1), at(a, b + 1));
          }
        }
      }
    }
  }
  return soup;
}

TriangleSoup torus(int major_segments, int minor_segments) {
  if (major_segments < 3 || minor_segments < 3) throw std::invalid_argument("torus: fewer than 3 segments");
  const auto m = static_cast<std::size_t>(major_segments);
  const auto n = static_cast<std::size_t>(minor_segments);
  constexpr double major_radius = 1.0;
  constexpr double minor_radius = 0.35;
  TriangleSoup soup;
  for (std::size_t i = 0; i < m; ++i) {
    const double u = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(m);
    for (std::size_t j = 0; j < n; ++j) {
      const double v = 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n);
      const double r = major_radius + minor_radius * std::cos(v);
      soup.positions.push_back({r * std::cos(u), r * std::sin(u), minor_radius * std::sin(v)});
    }
  }
  const auto at = [&](std::size_t i, std::size_t j) { return index((i % m) * n + j % n); };
  // (i, j), (i+1, j), (i+1, j+1), (i, j+1) runs counter-clockwise seen from outside.
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      soup.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      soup.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return soup;
}

TriangleSoup pretzel(int genus, int resolution) {
  if (genus < 0 || resolution < 1) throw std::invalid_argument("pretzel: negative genus or resolution below 1");
  const int k = resolution;
  const std::array<int, 3> dims{(2 * genus + 1) * k, 3 * k, k};
  const auto inside = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= dims[0] || y >= dims[1] || z >= dims[2]) return false;
    const bool hole_column = (x / k) % 2 == 1;
    return !(hole_column && y / k == 1);
  };
  TriangleSoup soup;
  std::map<std::array<int, 3>, VertexIndex> vertex_of;
  const auto vertex = [&](const std::array<int, 3>& p) {
    const auto [it, inserted] = vertex_of.try_emplace(p, index(soup.positions.size()));
    if (inserted) {
      soup.positions.push_back({static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2])});
    }
    return it->second;
  };
  for (int x = 0; x < dims[0]; ++x) {
    for (int y = 0; y < dims[1]; ++y) {
      for (int z = 0; z < dims[2]; ++z) {
        if (!inside(x, y, z)) continue;
        for (std::size_t axis = 0; axis < 3; ++axis) {
          // (axis, b, c) is a right-handed frame, so corners p, p+b, p+b+c, p+c run counter-clockwise
          // seen from the positive side.
          const std::size_t b = (axis + 1) % 3;
          const std::size_t c = (axis + 2) % 3;
          for (const int side : {0, 1}) {
            std::array<int, 3> neighbour{x, y, z};
            neighbour[axis] += side == 1 ? 1 : -1;
            if (inside(neighbour[0], neighbour[1], neighbour[2])) continue;
            std::array<int, 3> p{x, y, z};
            p[axis] += side;
            std::array<int, 3> pb = p;
            pb[b] += 1;
            std::array<int, 3> pc = p;
            pc[c] += 1;
            std::array<int, 3> pbc = pb;
            pbc[c] += 1;
            std::array<VertexIndex, 4> q{vertex(p), vertex(pb), vertex(pbc), vertex(pc)};
            if (side == 0) std::swap(q[1], q[3]);
            // Alternating diagonals give valences 4 and 8 as well as 6.
            if ((x + y + z) % 2 == 0) {
              soup.triangles.push_back({q[0], q[1], q[2]});
              soup.triangles.push_back({q[0], q[2], q[3]});
            } else {
              soup.triangles.push_back({q[1], q[2], q[3]});
              soup.triangles.push_back({q[1], q[3], q[0]});
            }
          }
        }
      }
    }
  }
  // Two gentle umbrella-smoothing steps round the voxel corners; bars are at least one voxel thick, so the
  // surface stays embedded.
  for (int step = 0; step < 2; ++step) {
    std::vector<Vec3> sum(soup.positions.size());
    std::vector<double> count(soup.positions.size(), 0.0);
    for (const Triangle& t : soup.triangles) {
      for (std::size_t c = 0; c < 3; ++c) {
        sum[t[c]] += soup.positions[t[(c + 1) % 3]];
        count[t[c]] += 1.0;
      }
    }
    for (std::size_t v = 0; v < soup.positions.size(); ++v) {
      soup.positions[v] = 0.7 * soup.positions[v] + 0.3 * (sum[v] / count[v]);
    }
  }
  return soup;
}

TriangleSoup disjoint_union(const TriangleSoup& a, const TriangleSoup& b, const Vec3& offset) {
  TriangleSoup result = a;
  const auto shift = index(a.positions.size());
  for (const Vec3& p : b.positions) result.positions.push_back(p + offset);
  for (const Triangle& t : b.triangles) result.triangles.push_back({t[0] + shift, t[1] + shift, t[2] + shift});
  if (!a.colors.empty() && !b.colors.empty()) {
    result.colors.insert(result.colors.end(), b.colors.begin(), b.colors.end());
  } else {
    result.colors.clear();
  }
  return result;
}

TriangleSoup side_by_side(const std::vector<TriangleSoup>& parts) {
  TriangleSoup result = parts.front();
  for (std::size_t i = 1; i < parts.size(); ++i) {
    // Side by side along x with a gap, so the union stays embedded.
    const double gap = 0.25 * norm(bbox_max(parts[i]) - bbox_min(parts[i]));
    const double shift = bbox_max(result).x - bbox_min(parts[i]).x + gap;
    result = disjoint_union(result, parts[i], {shift, 0.0, 0.0});
  }
  return result;
}

}  // namespace mesh567::generate
