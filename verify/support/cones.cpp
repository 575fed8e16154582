#include "verify/support/cones.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/generate/closed_meshes.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::verify {

TriangleSoup cone(int sides, double height, double spike) {
  const auto n = static_cast<VertexIndex>(sides);
  TriangleSoup soup;
  soup.positions.push_back({0.0, 0.0, height});
  for (VertexIndex k = 0; k < n; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / n;
    soup.positions.push_back({std::cos(angle), std::sin(angle), 0.0});
  }
  soup.positions[1] = {1.0 + spike, 0.0, 0.0};
  soup.positions.push_back({0.0, 0.0, 0.0});
  const VertexIndex apex = 0, centre = n + 1;
  for (VertexIndex k = 0; k < n; ++k) {
    const VertexIndex b = 1 + k, next = 1 + (k + 1) % n;
    soup.triangles.push_back({apex, b, next});
    soup.triangles.push_back({centre, next, b});
  }
  return soup;
}

rc::Gen<TriangleSoup> cones() {
  // At the full size: inRange scales its range with rapidcheck's size, which would keep most cones flat.
  return rc::gen::resize(rc::kNominalSize, rc::gen::exec([] {
    const int sides = *rc::gen::inRange(5, 17);
    const double height = 0.25 * *rc::gen::inRange(1, 17);
    const double spike = *rc::gen::element(0.0, 0.25, 0.5, 1.0);
    std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
    return generate::shuffled(cone(sides, height, spike), rng);
  }));
}

rc::Gen<InputAtRigidity> inputs_with_tips() {
  return rc::gen::oneOf(rc::gen::exec([] { return InputAtRigidity{*cones(), *rc::gen::element(0.15, 0.5, 0.9)}; }),
                        rc::gen::exec([] { return InputAtRigidity{*rc::gen::resize(15, any_mesh()), 0.15}; }));
}

LopsidedCone lopsided_cone(double offset) {
  constexpr int kSides = 8;
  constexpr double kHeight = 0.3;
  constexpr double kRingRadius = 0.4;
  LopsidedCone out{cone(kSides, kHeight, 0.0), {}};
  // The cone is convex: its height over (x, y) is that of the lowest side's plane there. Side k's plane
  // falls from the apex towards its outward direction u_k (halfway between b_k's and b_k+1's angles),
  // reaching z = 0 at distance cos(pi / sides).
  const double step = 2.0 * std::numbers::pi / kSides;
  const auto lifted = [&](double x, double y) {
    double reach = 0.0;
    for (int k = 0; k < kSides; ++k) {
      const double u = (k + 0.5) * step;
      reach = std::max(reach, (std::cos(u) * x + std::sin(u) * y) / std::cos(0.5 * step));
    }
    return Vec3{x, y, kHeight * (1.0 - reach)};
  };
  out.mesh = out.input;
  const double towards = 0.5 * step;
  const auto ring = static_cast<VertexIndex>(out.mesh.positions.size());
  for (int k = 0; k < kSides; ++k) {
    out.mesh.positions.push_back(lifted(offset * std::cos(towards) + kRingRadius * std::cos(k * step),
                                        offset * std::sin(towards) + kRingRadius * std::sin(k * step)));
  }
  std::erase_if(out.mesh.triangles, [](const Triangle& t) { return t[0] == 0; });
  for (VertexIndex k = 0; k < kSides; ++k) {
    const VertexIndex m = ring + k, m_next = ring + (k + 1) % kSides;
    const VertexIndex b = 1 + k, b_next = 1 + (k + 1) % kSides;
    out.mesh.triangles.push_back({0, m, m_next});
    out.mesh.triangles.push_back({m, b, b_next});
    out.mesh.triangles.push_back({m, b_next, m_next});
  }
  return out;
}

}  // namespace mesh567::verify
