#include "verify/support/fanned_box.hpp"

#include <random>

#include "core/generate/closed_meshes.hpp"

namespace mesh567::verify {

TriangleSoup fanned_box(const std::vector<double>& xs, double fan_x) {
  TriangleSoup box;
  const auto add = [&](double x, double y, double z) {
    box.positions.push_back({x, y, z});
    return static_cast<VertexIndex>(box.positions.size() - 1);
  };
  const double width = xs.back();
  std::vector<VertexIndex> top_back, bottom_back;
  for (const double x : xs) {
    top_back.push_back(add(x, 1.0, 1.0));
    bottom_back.push_back(add(x, 1.0, 0.0));
  }
  const std::vector<VertexIndex> top_front{add(0.0, 0.0, 1.0), add(fan_x, 0.0, 1.0), add(width, 0.0, 1.0)};
  const std::vector<VertexIndex> bottom_front{add(0.0, 0.0, 0.0), add(fan_x, 0.0, 0.0), add(width, 0.0, 0.0)};
  const VertexIndex p = top_front[1];
  const VertexIndex q = bottom_front[1];
  const std::size_t n = xs.size() - 1;
  // Top (+z) and bottom (−z): the fans from P and Q.
  box.triangles.push_back({p, top_front[2], top_back[n]});
  box.triangles.push_back({q, bottom_back[n], bottom_front[2]});
  for (std::size_t i = 0; i < n; ++i) {
    box.triangles.push_back({p, top_back[i + 1], top_back[i]});
    box.triangles.push_back({q, bottom_back[i], bottom_back[i + 1]});
  }
  box.triangles.push_back({p, top_back[0], top_front[0]});
  box.triangles.push_back({q, bottom_front[0], bottom_back[0]});
  // Back (+y) and front (−y): strips between the bottom and top edges.
  for (std::size_t i = 0; i < n; ++i) {
    box.triangles.push_back({bottom_back[i], top_back[i], top_back[i + 1]});
    box.triangles.push_back({bottom_back[i], top_back[i + 1], bottom_back[i + 1]});
  }
  for (std::size_t i = 0; i < 2; ++i) {
    box.triangles.push_back({bottom_front[i], bottom_front[i + 1], top_front[i + 1]});
    box.triangles.push_back({bottom_front[i], top_front[i + 1], top_front[i]});
  }
  // Left (−x) and right (+x).
  box.triangles.push_back({bottom_front[0], top_front[0], top_back[0]});
  box.triangles.push_back({bottom_front[0], top_back[0], bottom_back[0]});
  box.triangles.push_back({bottom_front[2], bottom_back[n], top_back[n]});
  box.triangles.push_back({bottom_front[2], top_back[n], top_front[2]});
  return box;
}

rc::Gen<TriangleSoup> fanned_box() {
  return rc::gen::exec([] {
    const int count = *rc::gen::inRange(4, 32);
    std::vector<double> xs{0.0};
    for (int i = 1; i < count; ++i) xs.push_back(xs.back() + 0.05 * *rc::gen::inRange(1, 21));
    const double fan_x = xs.back() * (*rc::gen::inRange(1, 100) / 100.0);
    std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
    return generate::shuffled(fanned_box(xs, fan_x), rng);
  });
}

}  // namespace mesh567::verify
