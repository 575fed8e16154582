#include "core/patterns/low_valence_patterns.hpp"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/patterns/low_valence_patterns_json.hpp"

namespace mesh567 {
namespace {

int position_of(const std::vector<int>& cycle, int vertex) {
  const auto it = std::find(cycle.begin(), cycle.end(), vertex);
  return it == cycle.end() ? -1 : static_cast<int>(it - cycle.begin());
}

// True when a -> b is a directed edge of the open hole's boundary cycle.
bool on_cycle(const std::vector<int>& cycle, int a, int b) {
  const int i = position_of(cycle, a);
  return i >= 0 && cycle[static_cast<std::size_t>((i + 1) % static_cast<int>(cycle.size()))] == b;
}

// Fills the hole bounded by the link cycle x_0 -> x_1 -> ... greedily from its boundary inward. A
// triangulated disk can always be shelled, and any partial shelling extends, so the greedy choice of the
// first legal face never gets stuck on a valid pattern.
std::vector<int> insertion_order(const LowValencePattern& p) {
  std::vector<int> cycle;
  for (int i = 0; i < p.n; ++i) cycle.push_back(1 + i);
  std::vector<bool> placed(p.triangles.size(), false);
  std::vector<int> order;
  while (order.size() < p.triangles.size()) {
    bool progressed = false;
    for (std::size_t t = 0; t < p.triangles.size() && !progressed; ++t) {
      if (placed[t]) continue;
      for (int r = 0; r < 3 && !progressed; ++r) {
        const int a = p.triangles[t][static_cast<std::size_t>(r)];
        const int b = p.triangles[t][static_cast<std::size_t>((r + 1) % 3)];
        const int c = p.triangles[t][static_cast<std::size_t>((r + 2) % 3)];
        if (!on_cycle(cycle, a, b)) continue;
        const bool bc = on_cycle(cycle, b, c);
        const bool ca = on_cycle(cycle, c, a);
        if (bc && ca && cycle.size() == 3) {
          cycle.clear();
        } else if (bc && !ca) {
          cycle.erase(cycle.begin() + position_of(cycle, b));
        } else if (!bc && !ca && position_of(cycle, c) < 0) {
          cycle.insert(cycle.begin() + position_of(cycle, a) + 1, c);
        } else {
          continue;  // the (c, a) case is met again with the triangle rotated
        }
        placed[t] = true;
        order.push_back(static_cast<int>(t));
        progressed = true;
      }
    }
    if (!progressed) throw std::logic_error("pattern " + p.name + " is not a triangulated disk");
  }
  return order;
}

LowValencePattern parse(const nlohmann::json& j) {
  LowValencePattern p;
  p.name = j.at("name").get<std::string>();
  p.n = j.at("n").get<int>();
  p.declared_v_valence = j.at("v_final_valence").get<int>();
  const auto link = j.at("link").get<std::vector<std::string>>();
  std::map<std::string, int> local{{"v", 0}};
  for (std::size_t i = 0; i < link.size(); ++i) {
    local[link[i]] = 1 + static_cast<int>(i);
    p.declared_gains.push_back(j.at("gains").at(link[i]).get<int>());
  }
  for (const auto& vertex : j.at("vertices")) {
    const auto type = vertex.at("type").get<std::string>();
    if (type != "spoke" && type != "face") continue;
    PatternPoint point;
    point.declared_valence = vertex.at("valence").get<int>();
    if (type == "spoke") {
      const auto spoke = vertex.at("spoke").get<std::string>();  // "v-x"
      point.on_spoke = true;
      point.sector = local.at(spoke.substr(2)) - 1;
      const Rational t = Rational::parse(vertex.at("t").get<std::string>());
      point.bary = {Rational(1) - t, t, Rational(0)};
    } else {
      point.sector = vertex.at("sector").get<int>();
      for (std::size_t k = 0; k < 3; ++k) {
        point.bary[k] = Rational::parse(vertex.at("bary").at(k).get<std::string>());
      }
      const auto corners = vertex.at("sector_face").get<std::vector<std::string>>();
      const int s = point.sector;
      if (corners.size() != 3 || local.at(corners[0]) != 0 || local.at(corners[1]) != 1 + s ||
          local.at(corners[2]) != 1 + (s + 1) % p.n) {
        throw std::logic_error("pattern " + p.name + ": sector_face does not match the sector");
      }
    }
    local[vertex.at("id").get<std::string>()] = p.n + 1 + static_cast<int>(p.points.size());
    p.points.push_back(point);
  }
  for (const auto& t : j.at("triangles")) {
    p.triangles.push_back({local.at(t.at(0).get<std::string>()), local.at(t.at(1).get<std::string>()),
                           local.at(t.at(2).get<std::string>())});
  }
  p.triangle_sector = j.at("triangle_sector").get<std::vector<int>>();
  p.insertion_order = insertion_order(p);
  return p;
}

const LowValencePattern& pattern_named(const std::string& name) {
  static const std::vector<LowValencePattern> patterns = [] {
    std::vector<LowValencePattern> all;
    const auto file = nlohmann::json::parse(detail::kLowValencePatternsJson);
    for (const auto& j : file.at("patterns")) {
      all.push_back(parse(j));
    }
    return all;
  }();
  for (const auto& p : patterns) {
    if (p.name == name) return p;
  }
  throw std::logic_error("pattern " + name + " missing from core/patterns/low_valence_patterns.json");
}

}  // namespace

const LowValencePattern& valence3_pattern() { return pattern_named("v3_k111_new11_v5"); }
const LowValencePattern& valence4_pattern() { return pattern_named("v4_k0111_new13_v7"); }

}  // namespace mesh567
