#include "optimized/patterns.hpp"

#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "optimized/patterns_json.hpp"

namespace mesh567::optimized {
namespace {

Pattern parse(const nlohmann::json& j) {
  Pattern p;
  p.n = j.at("n").get<int>();
  std::map<std::string, int> local{{"v", 0}};
  const auto link = j.at("link").get<std::vector<std::string>>();
  for (std::size_t i = 0; i < link.size(); ++i) local[link[i]] = 1 + static_cast<int>(i);
  for (const auto& vertex : j.at("vertices")) {
    const auto type = vertex.at("type").get<std::string>();
    PatternPoint point;
    if (type == "spoke") {
      const auto spoke = vertex.at("spoke").get<std::string>();  // "v-x"
      point.sector = local.at(spoke.substr(2)) - 1;
      const Rational t = Rational::parse(vertex.at("t").get<std::string>());
      point.bary = {Rational(1) - t, t, Rational(0)};
    } else if (type == "face") {
      point.sector = vertex.at("sector").get<int>();
      for (std::size_t k = 0; k < 3; ++k) point.bary[k] = Rational::parse(vertex.at("bary").at(k).get<std::string>());
    } else {
      continue;
    }
    local[vertex.at("id").get<std::string>()] = p.n + 1 + static_cast<int>(p.points.size());
    p.points.push_back(point);
  }
  for (const auto& t : j.at("triangles")) {
    p.triangles.push_back({local.at(t.at(0).get<std::string>()), local.at(t.at(1).get<std::string>()),
                           local.at(t.at(2).get<std::string>())});
  }
  p.triangle_sector = j.at("triangle_sector").get<std::vector<int>>();
  if (p.triangle_sector.size() != p.triangles.size()) throw std::logic_error("pattern: one sector per triangle");
  return p;
}

const Pattern& named(const char* name) {
  static const std::map<std::string, Pattern> patterns = [] {
    std::map<std::string, Pattern> all;
    const auto file = nlohmann::json::parse(detail::kLowValencePatternsJson);
    for (const auto& j : file.at("patterns")) all.emplace(j.at("name").get<std::string>(), parse(j));
    return all;
  }();
  const auto it = patterns.find(name);
  if (it == patterns.end()) throw std::logic_error(std::string("pattern ") + name + " missing from the pattern file");
  return it->second;
}

}  // namespace

const Pattern& valence3_pattern() { return named("v3_k111_new11_v5"); }
const Pattern& valence4_pattern() { return named("v4_k0111_new13_v7"); }

}  // namespace mesh567::optimized
