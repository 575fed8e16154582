// The project's copy of the low-valence patterns, checked with exact rationals: every new point strictly
// inside its sector or on its spoke, the faces of each sector tiling it exactly (positive orientation,
// pairwise disjoint interiors, areas summing exactly to the sector's), the pattern a disk bounded by the
// link, valences and link gains as declared and optimal, and a closed manifold wherever it is applied.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include "core/exact_rational.hpp"
#include "core/patterns/low_valence_patterns.hpp"
#include "core/validate.hpp"
#include "verify/support/brute_force_counts.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567 {
namespace {

using Bary = std::array<Rational, 3>;

std::vector<const LowValencePattern*> patterns() { return {&valence3_pattern(), &valence4_pattern()}; }

// Local vertex `id` in the barycentric frame (v, x_s, x_{s+1}) of sector s, or nothing when it is not
// in the closed sector.
std::optional<Bary> in_sector(const LowValencePattern& p, int id, int s) {
  const int next = (s + 1) % p.n;
  if (id == 0) return Bary{Rational(1), Rational(0), Rational(0)};
  if (id == 1 + s) return Bary{Rational(0), Rational(1), Rational(0)};
  if (id == 1 + next) return Bary{Rational(0), Rational(0), Rational(1)};
  if (id <= p.n) return std::nullopt;
  const PatternPoint& q = p.points[static_cast<std::size_t>(id - p.n - 1)];
  if (q.sector == s) return q.bary;
  if (q.on_spoke && q.sector == next) return Bary{q.bary[0], Rational(0), q.bary[1]};
  return std::nullopt;
}

// Twice the signed area in the (β1, β2) plane, where the sector itself has area 1.
Rational det(const Bary& a, const Bary& b, const Bary& c) {
  return (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]);
}

// Two positively oriented triangles have disjoint interiors iff some edge of one has the other entirely
// on its non-positive side (separating axis theorem; for triangles the edge normals suffice).
bool interiors_disjoint(const std::array<Bary, 3>& s, const std::array<Bary, 3>& t) {
  const auto separates = [](const std::array<Bary, 3>& a, const std::array<Bary, 3>& b) {
    for (std::size_t e = 0; e < 3; ++e) {
      const Bary& p = a[e];
      const Bary& q = a[(e + 1) % 3];
      if (std::all_of(b.begin(), b.end(), [&](const Bary& r) { return det(p, q, r).sign() <= 0; })) return true;
    }
    return false;
  };
  return separates(s, t) || separates(t, s);
}

std::map<int, std::set<int>> neighbours(const LowValencePattern& p) {
  std::map<int, std::set<int>> n;
  for (const auto& t : p.triangles) {
    for (std::size_t k = 0; k < 3; ++k) {
      n[t[k]].insert(t[(k + 1) % 3]);
      n[t[(k + 1) % 3]].insert(t[k]);
    }
  }
  return n;
}

// The checker below is only as good as its arithmetic.
TEST(LowValencePatterns, RationalArithmeticIsExactAndRefusesOverflow) {
  EXPECT_EQ(Rational(6, -4), Rational(-3, 2));
  EXPECT_EQ(Rational::parse("27/40") + Rational::parse("-13/20"), Rational(1, 40));
  EXPECT_EQ(Rational(1, 3) * Rational(3, 7) - Rational(1, 7), Rational(0));
  EXPECT_EQ(Rational(2, 3) / Rational(4, 9), Rational(3, 2));
  EXPECT_LT(Rational(1, 3), Rational(1, 2));
  EXPECT_GT(Rational(-1, 3), Rational(-1, 2));
  EXPECT_EQ(Rational(7, 20).to_double(), 7.0 / 20.0);
  EXPECT_THROW(Rational(1, 0), std::invalid_argument);
  EXPECT_THROW(Rational::parse("1/x"), std::invalid_argument);
  EXPECT_THROW(Rational::parse(""), std::invalid_argument);
  const Rational big(std::int64_t{1} << 62);
  EXPECT_THROW(big * Rational(4), std::overflow_error);
  EXPECT_THROW(big + big, std::overflow_error);
  EXPECT_THROW(Rational(std::int64_t{1} << 60).to_double(), std::overflow_error);
}

TEST(LowValencePatterns, PointsLieStrictlyInsideTheirSectorOrOnTheirSpoke) {
  for (const LowValencePattern* p : patterns()) {
    SCOPED_TRACE(p->name);
    std::map<int, std::set<Rational>> spoke_ts;
    for (const PatternPoint& q : p->points) {
      ASSERT_GE(q.sector, 0);
      ASSERT_LT(q.sector, p->n);
      EXPECT_EQ(q.bary[0] + q.bary[1] + q.bary[2], Rational(1));
      if (q.on_spoke) {
        EXPECT_EQ(q.bary[2], Rational(0));
        EXPECT_GT(q.bary[0], Rational(0));
        EXPECT_GT(q.bary[1], Rational(0));
        EXPECT_TRUE(spoke_ts[q.sector].insert(q.bary[1]).second) << "two points at one spoke position";
      } else {
        for (const Rational& b : q.bary) EXPECT_GT(b, Rational(0));
      }
    }
  }
}

TEST(LowValencePatterns, FacesTileEachSectorExactly) {
  for (const LowValencePattern* p : patterns()) {
    SCOPED_TRACE(p->name);
    ASSERT_EQ(p->triangle_sector.size(), p->triangles.size());
    std::vector<Rational> area(static_cast<std::size_t>(p->n));
    std::vector<std::vector<std::array<Bary, 3>>> placed(static_cast<std::size_t>(p->n));
    for (std::size_t t = 0; t < p->triangles.size(); ++t) {
      const int s = p->triangle_sector[t];
      std::array<Bary, 3> corners;
      for (std::size_t k = 0; k < 3; ++k) {
        const auto b = in_sector(*p, p->triangles[t][k], s);
        ASSERT_TRUE(b.has_value()) << "face " << t << " leaves sector " << s;
        corners[k] = *b;
      }
      const Rational a = det(corners[0], corners[1], corners[2]);
      EXPECT_GT(a, Rational(0)) << "face " << t << " is degenerate or inverted";
      for (const auto& other : placed[static_cast<std::size_t>(s)]) {
        EXPECT_TRUE(interiors_disjoint(corners, other)) << "face " << t << " overlaps another";
      }
      placed[static_cast<std::size_t>(s)].push_back(corners);
      area[static_cast<std::size_t>(s)] += a;
    }
    for (int s = 0; s < p->n; ++s) EXPECT_EQ(area[static_cast<std::size_t>(s)], Rational(1)) << "sector " << s;
  }
}

TEST(LowValencePatterns, IsADiskBoundedByTheLinkWithSpokesAsEdgeChains) {
  for (const LowValencePattern* p : patterns()) {
    SCOPED_TRACE(p->name);
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : p->triangles) {
      for (std::size_t k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    }
    std::set<std::pair<int, int>> edges;
    for (const auto& [e, count] : directed) {
      EXPECT_EQ(count, 1) << "directed edge " << e.first << "->" << e.second << " used twice";
      const bool link_edge = e.first >= 1 && e.first <= p->n && e.second == 1 + e.first % p->n;
      EXPECT_EQ(directed.count({e.second, e.first}), link_edge ? 0u : 1u) << e.first << "-" << e.second;
      edges.insert(std::minmax(e.first, e.second));
    }
    const long v = p->vertex_count();
    EXPECT_EQ(v - static_cast<long>(edges.size()) + static_cast<long>(p->triangles.size()), 1);
    for (int s = 0; s < p->n; ++s) {
      std::vector<std::pair<Rational, int>> chain{{Rational(0), 0}, {Rational(1), 1 + s}};
      for (std::size_t i = 0; i < p->points.size(); ++i) {
        const PatternPoint& q = p->points[i];
        if (q.on_spoke && q.sector == s) chain.emplace_back(q.bary[1], p->n + 1 + static_cast<int>(i));
      }
      std::sort(chain.begin(), chain.end());
      for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
        EXPECT_TRUE(edges.count(std::minmax(chain[i].second, chain[i + 1].second))) << "spoke " << s << " broken";
      }
    }
  }
}

TEST(LowValencePatterns, ValencesAndLinkGainsAreAsDeclaredAndOptimal) {
  for (const LowValencePattern* p : patterns()) {
    SCOPED_TRACE(p->name);
    const auto n = neighbours(*p);
    EXPECT_EQ(static_cast<int>(n.at(0).size()), p->declared_v_valence);
    EXPECT_GE(p->declared_v_valence, 5);
    EXPECT_LE(p->declared_v_valence, 7);
    int total = 0;
    int most = 0;
    for (int i = 0; i < p->n; ++i) {
      const std::set<int>& around = n.at(1 + i);
      for (int j = 0; j < p->n; ++j) {
        const bool adjacent = j == (i + 1) % p->n || i == (j + 1) % p->n;
        if (j != i && !adjacent) {
          EXPECT_FALSE(around.count(1 + j)) << "chord between link vertices";
        }
      }
      // In the old star a link vertex saw v and its two link neighbours.
      const int gain = static_cast<int>(around.size()) - 3;
      EXPECT_EQ(gain, p->declared_gains[static_cast<std::size_t>(i)]) << "link vertex " << i;
      total += gain;
      most = std::max(most, gain);
    }
    EXPECT_EQ(total, 3);
    EXPECT_EQ(most, 1);
    for (std::size_t i = 0; i < p->points.size(); ++i) {
      const int valence = static_cast<int>(n.at(p->n + 1 + static_cast<int>(i)).size());
      EXPECT_EQ(valence, p->points[i].declared_valence) << "point " << i;
      EXPECT_GE(valence, 5);
      EXPECT_LE(valence, 7);
    }
    for (const auto& t : p->triangles) {
      EXPECT_TRUE(std::any_of(t.begin(), t.end(), [&](int id) { return id == 0 || id > p->n; }))
          << "a face on link vertices only would duplicate the face outside a valence-3 star";
    }
  }
}

// Applies `p` to vertex `centre` of `soup` with x_0 = the link vertex at `rotation`, independently of
// reference/low_valence.cpp.
TriangleSoup apply_to_soup(const TriangleSoup& soup, const LowValencePattern& p, VertexIndex centre, int rotation) {
  std::map<VertexIndex, VertexIndex> next;
  TriangleSoup out{soup.positions, {}, {}};
  for (const Triangle& t : soup.triangles) {
    const auto it = std::find(t.begin(), t.end(), centre);
    if (it == t.end()) {
      out.triangles.push_back(t);
      continue;
    }
    const auto k = static_cast<std::size_t>(it - t.begin());
    next[t[(k + 1) % 3]] = t[(k + 2) % 3];
  }
  std::vector<VertexIndex> local{centre, next.begin()->first};
  for (int r = 0; r < rotation; ++r) local[1] = next.at(local[1]);
  while (local.size() < static_cast<std::size_t>(p.n) + 1) local.push_back(next.at(local.back()));
  for (const PatternPoint& q : p.points) {
    const auto s = static_cast<std::size_t>(q.sector);
    const std::array<VertexIndex, 3> c{local[0], local[1 + s], local[1 + (s + 1) % static_cast<std::size_t>(p.n)]};
    Vec3 x;
    for (std::size_t k = 0; k < 3; ++k) x += q.bary[k].to_double() * soup.positions[c[k]];
    local.push_back(static_cast<VertexIndex>(out.positions.size()));
    out.positions.push_back(x);
  }
  for (const auto& t : p.triangles) {
    out.triangles.push_back({local[static_cast<std::size_t>(t[0])], local[static_cast<std::size_t>(t[1])],
                             local[static_cast<std::size_t>(t[2])]});
  }
  return out;
}

TEST(LowValencePatterns, AppliedToClosedMeshesInEveryRotationGivesClosedManifolds) {
  // (mesh, a vertex of valence 3 or 4 in it)
  const std::vector<std::pair<TriangleSoup, VertexIndex>> cases{
      {verify::tetrahedron(), 0}, {verify::bipyramid(3), 0}, {verify::octahedron(), 0},
      {verify::bipyramid(4), 0},  {verify::bipyramid(9), 0}, {verify::bipyramid(3), 4}};
  for (const auto& [soup, seed] : cases) {
    // Apply at the first vertex of the wanted valence at or after `seed`.
    const auto before = verify::brute_force_counts(soup);
    std::vector<int> valence(soup.positions.size(), 0);
    for (const Triangle& t : soup.triangles) {
      for (VertexIndex v : t) ++valence[v];
    }
    for (const LowValencePattern* p : patterns()) {
      for (VertexIndex centre = seed; centre < soup.positions.size(); ++centre) {
        if (valence[centre] != p->n) continue;
        for (int rotation = 0; rotation < p->n; ++rotation) {
          SCOPED_TRACE(p->name + " at " + std::to_string(centre) + " rotation " + std::to_string(rotation));
          const TriangleSoup out = apply_to_soup(soup, *p, centre, rotation);
          const ValidationReport report = validate(out);
          EXPECT_TRUE(report.valid) << (report.problems.empty() ? "" : report.problems.front());
          const auto after = verify::brute_force_counts(out);
          ASSERT_EQ(after.components.size(), before.components.size());
          EXPECT_EQ(after.components[0].euler_characteristic(), before.components[0].euler_characteristic());
          EXPECT_EQ(after.faces, before.faces - p->n + static_cast<long>(p->triangles.size()));
        }
        break;
      }
    }
  }
}

TEST(LowValencePatterns, ProjectCopyCarriesProvenanceAndMatchesWhatTheLibraryUses) {
  std::ifstream in(std::string(MESH567_SOURCE_DIR) + "/core/patterns/low_valence_patterns.json");
  ASSERT_TRUE(in.good());
  const auto j = nlohmann::json::parse(in);
  const auto& provenance = j.at("provenance");
  EXPECT_NE(provenance.at("source").get<std::string>().find("shared/patterns/low_valence_patterns.json"),
            std::string::npos);
  EXPECT_EQ(provenance.at("source_sha256").get<std::string>().size(), 64u);
  std::map<std::string, const LowValencePattern*> used{{valence3_pattern().name, &valence3_pattern()},
                                                       {valence4_pattern().name, &valence4_pattern()}};
  ASSERT_EQ(j.at("patterns").size(), used.size());
  for (const auto& pj : j.at("patterns")) {
    const LowValencePattern& p = *used.at(pj.at("name").get<std::string>());
    EXPECT_EQ(pj.at("sum_gain").get<int>(), 3);
    EXPECT_EQ(pj.at("max_gain").get<int>(), 1);
    EXPECT_EQ(pj.at("new_vertices").get<std::size_t>(), p.points.size());
    EXPECT_EQ(pj.at("triangles").size(), p.triangles.size());
    std::vector<int> all(p.triangles.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    EXPECT_TRUE(std::is_permutation(p.insertion_order.begin(), p.insertion_order.end(), all.begin(), all.end()));
  }
}

}  // namespace
}  // namespace mesh567
