#include "verify/support/closed_mesh_generators.hpp"

#include <cstdint>
#include <random>
#include <vector>

namespace mesh567::verify {

rc::Gen<TriangleSoup> closed_mesh_of_genus(int genus) {
  return rc::gen::withSize([genus](int size) {
    return rc::gen::apply(
        [genus](int level, bool variant, int edits, std::uint64_t seed) {
          std::mt19937_64 rng(seed);
          return generate::shuffled(
              generate::randomly_edited(generate::base_surface(genus, level, variant), edits, rng), rng);
        },
        rc::gen::inRange(0, 1 + size / 25), rc::gen::arbitrary<bool>(), rc::gen::inRange(0, 1 + 6 * size),
        rc::gen::arbitrary<std::uint64_t>());
  });
}

rc::Gen<TriangleSoup> closed_mesh() {
  return rc::gen::mapcat(rc::gen::inRange(0, 11), [](int genus) { return closed_mesh_of_genus(genus); });
}

rc::Gen<TriangleSoup> stress_mesh() {
  const auto platonic = rc::gen::element(generate::tetrahedron(), generate::octahedron(), generate::icosahedron());
  const auto bipyramids = rc::gen::map(rc::gen::inRange(3, 260), [](int k) { return generate::bipyramid(k); });
  const auto low_cluster = rc::gen::apply(
      [](int genus, int level, bool variant, int splits, std::uint64_t seed) {
        std::mt19937_64 rng(seed);
        return generate::shuffled(
            generate::with_low_valence_cluster(generate::base_surface(genus, level, variant), splits, rng), rng);
      },
      rc::gen::inRange(0, 3), rc::gen::inRange(0, 3), rc::gen::arbitrary<bool>(), rc::gen::inRange(1, 60),
      rc::gen::arbitrary<std::uint64_t>());
  const auto high_cluster = rc::gen::apply(
      [](int genus, int level, int centres, int collapses, std::uint64_t seed) {
        std::mt19937_64 rng(seed);
        return generate::shuffled(
            generate::with_high_valence_cluster(generate::base_surface(genus, level, true), centres, collapses, rng),
            rng);
      },
      rc::gen::inRange(0, 2), rc::gen::inRange(2, 5), rc::gen::inRange(1, 6), rc::gen::inRange(1, 80),
      rc::gen::arbitrary<std::uint64_t>());
  return rc::gen::oneOf(platonic, bipyramids, low_cluster, high_cluster);
}

rc::Gen<TriangleSoup> several_components() {
  const auto part = rc::gen::scale(0.3, rc::gen::oneOf(closed_mesh(), stress_mesh()));
  return rc::gen::mapcat(rc::gen::inRange(2, 4), [part](int count) {
    return rc::gen::map(rc::gen::container<std::vector<TriangleSoup>>(static_cast<std::size_t>(count), part),
                        [](const std::vector<TriangleSoup>& parts) { return generate::side_by_side(parts); });
  });
}

rc::Gen<TriangleSoup> any_mesh() { return rc::gen::oneOf(closed_mesh(), stress_mesh(), several_components()); }

}  // namespace mesh567::verify

namespace mesh567 {

void showValue(const TriangleSoup& soup, std::ostream& os) {
  os << soup.positions.size() << " vertices, " << soup.triangles.size() << " faces";
  if (soup.triangles.size() > 64) return;
  os << "\npositions:";
  for (const Vec3& p : soup.positions) os << " {" << p.x << ", " << p.y << ", " << p.z << "}";
  os << "\ntriangles:";
  for (const Triangle& t : soup.triangles) os << " {" << t[0] << ", " << t[1] << ", " << t[2] << "}";
}

}  // namespace mesh567
