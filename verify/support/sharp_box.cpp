#include "verify/support/sharp_box.hpp"

#include <array>
#include <map>
#include <random>
#include <tuple>

#include "core/generate/closed_meshes.hpp"

namespace mesh567::verify {

TriangleSoup sharp_box(const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<double>& zs) {
  const std::array<const std::vector<double>*, 3> axis{&xs, &ys, &zs};
  TriangleSoup box;
  std::map<std::array<std::size_t, 3>, VertexIndex> index;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    for (std::size_t j = 0; j < ys.size(); ++j) {
      for (std::size_t k = 0; k < zs.size(); ++k) {
        const bool on_side = i == 0 || i + 1 == xs.size() || j == 0 || j + 1 == ys.size() || k == 0 ||
                             k + 1 == zs.size();
        if (!on_side) continue;
        index[{i, j, k}] = static_cast<VertexIndex>(box.positions.size());
        box.positions.push_back({xs[i], ys[j], zs[k]});
      }
    }
  }
  // Side `normal_axis` at its low (sign -1) or high (sign +1) end: a grid over the two other axes.
  for (std::size_t normal_axis = 0; normal_axis < 3; ++normal_axis) {
    const std::size_t u = (normal_axis + 1) % 3, w = (normal_axis + 2) % 3;
    for (const int sign : {-1, 1}) {
      const std::size_t level = sign < 0 ? 0 : axis[normal_axis]->size() - 1;
      for (std::size_t a = 0; a + 1 < axis[u]->size(); ++a) {
        for (std::size_t b = 0; b + 1 < axis[w]->size(); ++b) {
          const auto at = [&](std::size_t da, std::size_t db) {
            std::array<std::size_t, 3> cell{};
            cell[normal_axis] = level;
            cell[u] = a + da;
            cell[w] = b + db;
            return index.at(cell);
          };
          // (u, w, normal) is right-handed, so corners counter-clockwise in (u, w) face +normal.
          std::array<VertexIndex, 4> quad{at(0, 0), at(1, 0), at(1, 1), at(0, 1)};
          if (sign < 0) std::swap(quad[1], quad[3]);
          box.triangles.push_back({quad[0], quad[1], quad[2]});
          box.triangles.push_back({quad[0], quad[2], quad[3]});
        }
      }
    }
  }
  return box;
}

rc::Gen<TriangleSoup> sharp_box() {
  return rc::gen::exec([] {
    std::array<std::vector<double>, 3> coordinates;
    for (std::vector<double>& c : coordinates) {
      const int count = *rc::gen::inRange(2, 7);
      c.push_back(0.0);
      for (int i = 1; i < count; ++i) c.push_back(c.back() + 0.2 + 0.1 * *rc::gen::inRange(0, 19));
    }
    std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
    return generate::shuffled(sharp_box(coordinates[0], coordinates[1], coordinates[2]), rng);
  });
}

rc::Gen<TriangleSoup> crowded_crease_box() {
  return rc::gen::exec([] {
    std::array<std::vector<double>, 3> coordinates;
    const int along = *rc::gen::inRange(4, 12);
    coordinates[0].push_back(0.0);
    for (int i = 1; i < along; ++i) coordinates[0].push_back(coordinates[0].back() + 0.05 * *rc::gen::inRange(1, 7));
    for (std::size_t axis = 1; axis < 3; ++axis) {
      const int across = *rc::gen::inRange(2, 4);
      coordinates[axis].push_back(0.0);
      for (int i = 1; i < across; ++i) {
        coordinates[axis].push_back(coordinates[axis].back() + 0.25 * *rc::gen::inRange(1, 9));
      }
    }
    std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
    return generate::shuffled(sharp_box(coordinates[0], coordinates[1], coordinates[2]), rng);
  });
}

}  // namespace mesh567::verify
