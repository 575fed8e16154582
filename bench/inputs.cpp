#include "bench/inputs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <vector>

#include "core/io/read_mesh.hpp"
#include "core/numeric/face_geometry.hpp"
#include "core/validate.hpp"
#include "optimized/half_edge_mesh.hpp"

namespace mesh567::bench {

TriangleSoup icosphere(int frequency) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<Vec3, 12> corner{{{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                     {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}}};
  const std::array<std::array<int, 3>, 20> faces{{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                                  {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                  {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                                  {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}}};
  const int n = frequency;
  TriangleSoup soup;
  // A lattice point is identified by its non-zero integer weights on icosahedron corners, so points on
  // shared edges and corners are found again from the neighbouring face.
  std::map<std::vector<std::pair<int, int>>, VertexIndex> index;
  const auto vertex = [&](const std::array<int, 3>& f, int i, int j) {
    const std::array<int, 3> w{n - i - j, i, j};
    std::vector<std::pair<int, int>> key;
    for (std::size_t k = 0; k < 3; ++k) {
      if (w[k] != 0) key.emplace_back(f[k], w[k]);
    }
    std::sort(key.begin(), key.end());
    const auto [it, added] = index.emplace(key, static_cast<VertexIndex>(soup.positions.size()));
    if (added) {
      Vec3 p{};
      for (const auto& [c, weight] : key) p = p + (static_cast<double>(weight) / n) * corner[static_cast<std::size_t>(c)];
      soup.positions.push_back(p / norm(p));
    }
    return it->second;
  };
  for (const auto& f : faces) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) {
        soup.triangles.push_back({vertex(f, i, j), vertex(f, i + 1, j), vertex(f, i, j + 1)});
        if (i + j + 1 < n) soup.triangles.push_back({vertex(f, i + 1, j), vertex(f, i + 1, j + 1), vertex(f, i, j + 1)});
      }
    }
  }
  return soup;
}

int icosphere_frequency(std::size_t faces) {
  return std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(faces) / 20.0))));
}

TriangleSoup irregular_sphere(std::size_t faces) { return irregular(icosphere(icosphere_frequency(faces)), 0.03, 7); }

TriangleSoup noisy_torus(int major, int minor, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  const double pi = std::acos(-1.0);
  const double step = 2.0 * pi / major;
  TriangleSoup soup;
  for (int i = 0; i < major; ++i) {
    for (int j = 0; j < minor; ++j) {
      const double u = step * i;
      const double v = 2.0 * pi * j / minor;
      const Vec3 p{(1.0 + 0.4 * std::cos(v)) * std::cos(u), (1.0 + 0.4 * std::cos(v)) * std::sin(u), 0.4 * std::sin(v)};
      const double amount = noise * step * 0.4;
      soup.positions.push_back(p + Vec3{amount * jitter(rng), amount * jitter(rng), amount * jitter(rng)});
    }
  }
  const auto id = [&](int i, int j) { return static_cast<VertexIndex>(((i + major) % major) * minor + (j + minor) % minor); };
  for (int i = 0; i < major; ++i) {
    for (int j = 0; j < minor; ++j) {
      soup.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      soup.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return soup;
}

TriangleSoup irregular(const TriangleSoup& soup, double fraction, std::uint64_t seed) {
  using optimized::HalfEdgeMesh;
  using optimized::Index;
  HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(soup);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<Index> pick(0, mesh.edge_slots() - 1);
  const auto tries = static_cast<std::size_t>(fraction * mesh.edge_slots());
  const auto normal = [&](Index a, Index b, Index c) {
    return numeric::unit_normal(mesh.position(a), mesh.position(b), mesh.position(c));
  };
  for (std::size_t k = 0; k < tries; ++k) {
    const Index e = pick(rng);
    if (!mesh.can_flip(e)) continue;
    const Index h = HalfEdgeMesh::edge_halfedge(e);
    const Index x = mesh.tail(h), y = mesh.tip(h), o1 = mesh.opposite(h), o2 = mesh.opposite(h ^ 1U);
    const Vec3 before = normal(x, y, o1) + normal(y, x, o2);
    if (dot(normal(o1, x, o2), before) < 1.0 || dot(normal(o2, y, o1), before) < 1.0) continue;
    mesh.flip(e);
  }
  TriangleSoup out = mesh.to_soup();
  return validate(out).valid ? out : soup;
}

TriangleSoup cgal_mesh(const std::string& name) {
  const std::filesystem::path file = std::filesystem::path(MESH567_BENCH_MESH_DIR) / (name + ".off");
  if (!std::filesystem::exists(file)) return {};
  TriangleSoup soup = read_mesh(file).soup;
  drop_unreferenced_vertices(soup);
  return validate(soup).valid ? soup : TriangleSoup{};
}

}  // namespace mesh567::bench
