#include "bench/inputs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/input/load_input.hpp"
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

namespace {

// noisy_torus's plate, in units of its squares' side.
constexpr double kHoleRadius = 0.25;
constexpr double kHalfThickness = 0.1;

// Segments along a square's side, across a sheet from hole to square, around a rim's half circle and
// around the outer edge's half circle: proportions that keep the faces' sides within about 1:3.
struct PlateResolution {
  int side;
  int sheet;
  int rim;
  int edge;
};

PlateResolution plate_resolution(int side) {
  return {side, std::max(1, side / 2), std::max(2, side / 2), std::max(2, side / 3)};
}

std::size_t plate_faces(int genus, const PlateResolution& r) {
  const auto g = static_cast<std::size_t>(genus);
  const auto side = static_cast<std::size_t>(r.side);
  const auto across_cell = static_cast<std::size_t>(2 * r.sheet + r.rim);
  const std::size_t perimeter = 2 * (g + 1) * side;
  return 2 * (g * 4 * side * across_cell + perimeter * static_cast<std::size_t>(r.edge));
}

// Adds the two faces of the quad a, b, c, d (counter-clockwise seen from outside).
void add_quad(TriangleSoup& soup, VertexIndex a, VertexIndex b, VertexIndex c, VertexIndex d) {
  soup.triangles.push_back({a, b, c});
  soup.triangles.push_back({a, c, d});
}

// Moves each vertex by up to `noise` times its shortest edge in each coordinate.
void displace(TriangleSoup& soup, double noise, std::uint64_t seed) {
  std::vector<double> shortest(soup.positions.size(), std::numeric_limits<double>::infinity());
  for (const Triangle& t : soup.triangles) {
    for (std::size_t c = 0; c < 3; ++c) {
      const double length = norm(soup.positions[t[c]] - soup.positions[t[(c + 1) % 3]]);
      shortest[t[c]] = std::min(shortest[t[c]], length);
      shortest[t[(c + 1) % 3]] = std::min(shortest[t[(c + 1) % 3]], length);
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  for (std::size_t v = 0; v < soup.positions.size(); ++v) {
    const double amount = noise * shortest[v];
    const Vec3 offset{amount * jitter(rng), amount * jitter(rng), amount * jitter(rng)};
    soup.positions[v] += offset;
  }
}

}  // namespace

TriangleSoup noisy_torus(int genus, std::size_t faces, std::uint64_t seed) {
  if (genus < 1) throw std::invalid_argument("noisy_torus: genus below 1");
  PlateResolution r = plate_resolution(2);
  for (int side = 3; plate_faces(genus, plate_resolution(side)) <= 2 * faces; ++side) {
    const PlateResolution next = plate_resolution(side);
    const auto distance = [&](const PlateResolution& x) {
      const std::size_t n = plate_faces(genus, x);
      return n > faces ? n - faces : faces - n;
    };
    if (distance(next) < distance(r)) r = next;
  }
  const int q = r.side;
  const double pi = std::acos(-1.0);
  TriangleSoup soup;
  // The plate's two faces meet the rounded parts on a lattice of step 1/q: X in [0, genus q], Y in
  // [0, q]; a lattice vertex is shared by up to two squares and the outer edge.
  std::map<std::array<int, 3>, VertexIndex> lattice;
  const auto lattice_vertex = [&](int x, int y, bool top) {
    const auto [it, added] = lattice.try_emplace({x, y, top ? 1 : 0}, static_cast<VertexIndex>(soup.positions.size()));
    if (added) {
      soup.positions.push_back(
          {static_cast<double>(x) / q, static_cast<double>(y) / q, top ? kHalfThickness : -kHalfThickness});
    }
    return it->second;
  };
  // Each square is a strip of rings from its top boundary in to the hole, round the rim and out to its
  // bottom boundary; a ring point k (counter-clockwise from the square's corner at the origin) lies on
  // the ray from the hole's centre through boundary lattice point k, so no two rings cross.
  const int around = 4 * q;
  const int across = 2 * r.sheet + r.rim;
  for (int cell = 0; cell < genus; ++cell) {
    std::vector<VertexIndex> ring(static_cast<std::size_t>(around * (across + 1)));
    const auto at = [&](int k, int w) -> VertexIndex& { return ring[static_cast<std::size_t>(k * (across + 1) + w)]; };
    const Vec3 centre{cell + 0.5, 0.5, 0.0};
    for (int k = 0; k < around; ++k) {
      const int i = k % q;
      const std::array<std::array<int, 2>, 4> on_side{{{i, 0}, {q, i}, {q - i, q}, {0, q - i}}};
      const auto [dx, y] = on_side[static_cast<std::size_t>(k / q)];
      const int x = cell * q + dx;
      const Vec3 square{static_cast<double>(x) / q, static_cast<double>(y) / q, 0.0};
      const Vec3 outward = (square - centre) / norm(square - centre);
      const Vec3 rim = centre + kHoleRadius * outward;
      at(k, 0) = lattice_vertex(x, y, true);
      at(k, across) = lattice_vertex(x, y, false);
      for (int w = 1; w < across; ++w) {
        Vec3 p;
        if (w <= r.sheet) {
          p = rim + (1.0 - static_cast<double>(w) / r.sheet) * (square - rim) + Vec3{0, 0, kHalfThickness};
        } else if (w < r.sheet + r.rim) {
          const double angle = pi * (w - r.sheet) / r.rim;
          p = rim - (kHalfThickness * std::sin(angle)) * outward + Vec3{0, 0, kHalfThickness * std::cos(angle)};
        } else {
          p = rim + (static_cast<double>(w - r.sheet - r.rim) / r.sheet) * (square - rim) - Vec3{0, 0, kHalfThickness};
        }
        at(k, w) = static_cast<VertexIndex>(soup.positions.size());
        soup.positions.push_back(p);
      }
    }
    for (int k = 0; k < around; ++k) {
      const int next = (k + 1) % around;
      for (int w = 0; w < across; ++w) add_quad(soup, at(k, w), at(next, w), at(next, w + 1), at(k, w + 1));
    }
  }
  // The outer edge: half circles from the top face's perimeter out and down to the bottom face's, the
  // perimeter counter-clockwise; at the plate's corners they bulge along the diagonal.
  const int length = genus * q;
  std::vector<std::array<int, 2>> perimeter;
  for (int x = 0; x < length; ++x) perimeter.push_back({x, 0});
  for (int y = 0; y < q; ++y) perimeter.push_back({length, y});
  for (int x = length; x > 0; --x) perimeter.push_back({x, q});
  for (int y = q; y > 0; --y) perimeter.push_back({0, y});
  std::vector<VertexIndex> wall(perimeter.size() * static_cast<std::size_t>(r.edge + 1));
  const auto wall_at = [&](std::size_t j, int w) -> VertexIndex& {
    return wall[j * static_cast<std::size_t>(r.edge + 1) + static_cast<std::size_t>(w)];
  };
  for (std::size_t j = 0; j < perimeter.size(); ++j) {
    const auto [x, y] = perimeter[j];
    Vec3 outward{x == 0 ? -1.0 : x == length ? 1.0 : 0.0, y == 0 ? -1.0 : y == q ? 1.0 : 0.0, 0.0};
    outward = outward / norm(outward);
    const Vec3 base{static_cast<double>(x) / q, static_cast<double>(y) / q, 0.0};
    wall_at(j, 0) = lattice_vertex(x, y, true);
    wall_at(j, r.edge) = lattice_vertex(x, y, false);
    for (int w = 1; w < r.edge; ++w) {
      const double angle = pi * w / r.edge;
      wall_at(j, w) = static_cast<VertexIndex>(soup.positions.size());
      soup.positions.push_back(base + (kHalfThickness * std::sin(angle)) * outward +
                               Vec3{0, 0, kHalfThickness * std::cos(angle)});
    }
  }
  for (std::size_t j = 0; j < perimeter.size(); ++j) {
    const std::size_t next = (j + 1) % perimeter.size();
    for (int w = 0; w < r.edge; ++w) {
      add_quad(soup, wall_at(j, w), wall_at(j, w + 1), wall_at(next, w + 1), wall_at(next, w));
    }
  }
  displace(soup, 0.1, seed);
  return soup;
}

TriangleSoup irregular_torus(int genus, std::size_t faces) { return irregular(noisy_torus(genus, faces, 11), 0.03, 13); }

TriangleSoup midpoint_subdivision(const TriangleSoup& soup, int levels) {
  TriangleSoup out = soup;
  for (int level = 0; level < levels; ++level) {
    TriangleSoup finer;
    finer.positions = out.positions;
    std::unordered_map<std::uint64_t, VertexIndex> midpoint;
    const auto middle = [&](VertexIndex a, VertexIndex b) {
      const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
      const auto [it, added] = midpoint.try_emplace(key, static_cast<VertexIndex>(finer.positions.size()));
      if (added) finer.positions.push_back((out.positions[a] + out.positions[b]) / 2.0);
      return it->second;
    };
    for (const Triangle& t : out.triangles) {
      const VertexIndex ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
      finer.triangles.push_back({t[0], ab, ca});
      finer.triangles.push_back({ab, t[1], bc});
      finer.triangles.push_back({ca, bc, t[2]});
      finer.triangles.push_back({ab, bc, ca});
    }
    out = std::move(finer);
  }
  return out;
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
  LoadOptions options;
  options.require_valid = false;
  LoadedInput input = load_input(file, options);
  return input.validation.valid ? std::move(input.soup) : TriangleSoup{};
}

}  // namespace mesh567::bench
