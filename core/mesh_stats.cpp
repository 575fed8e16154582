#include "core/mesh_stats.hpp"

#include <algorithm>
#include <cstdint>
#include <iomanip>
#include <sstream>

#include "core/disjoint_sets.hpp"
#include "core/face_sides.hpp"
#include "core/validate.hpp"

namespace mesh567 {

namespace {

void add_topology(const TriangleSoup& soup, MeshStats& stats) {
  const std::size_t vertex_count = soup.positions.size();
  std::vector<int> valence(vertex_count, 0);
  const std::vector<FaceSide> sides = sorted_face_sides(soup);
  std::vector<std::pair<VertexIndex, VertexIndex>> edges;
  for (std::size_t i = 0; i < sides.size(); ++i) {
    if (i > 0 && sides[i].low == sides[i - 1].low && sides[i].high == sides[i - 1].high) continue;
    edges.emplace_back(sides[i].low, sides[i].high);
    ++valence[sides[i].low];
    ++valence[sides[i].high];
  }
  stats.edges = edges.size();

  DisjointSets components(vertex_count);
  std::vector<bool> referenced(vertex_count, false);
  std::vector<std::uint32_t> well_formed_faces;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    if (!well_formed(t, vertex_count)) continue;
    well_formed_faces.push_back(static_cast<std::uint32_t>(f));
    components.unite(t[0], t[1]);
    components.unite(t[0], t[2]);
    for (const VertexIndex v : t) referenced[v] = true;
  }

  // Components are numbered in order of their smallest face index.
  constexpr std::size_t kUnnumbered = static_cast<std::size_t>(-1);
  std::vector<std::size_t> number_of_root(vertex_count, kUnnumbered);
  std::vector<long> chi;
  const auto component_of = [&](VertexIndex v) -> std::size_t& { return number_of_root[components.find(v)]; };
  for (const std::uint32_t f : well_formed_faces) {
    std::size_t& number = component_of(soup.triangles[f][0]);
    if (number == kUnnumbered) {
      number = chi.size();
      chi.push_back(0);
    }
    ++chi[number];
  }
  for (const auto& [low, high] : edges) --chi[component_of(low)];
  std::size_t referenced_count = 0;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    if (!referenced[v]) continue;
    ++referenced_count;
    ++chi[component_of(static_cast<VertexIndex>(v))];
    ++stats.valence[valence[v]];
  }

  stats.components = chi.size();
  for (const long c : chi) {
    stats.euler_characteristic += c;
    stats.genus_per_component.push_back((2 - c) / 2);
    stats.genus += stats.genus_per_component.back();
  }
  if (!stats.valence.empty()) {
    stats.min_valence = stats.valence.begin()->first;
    stats.max_valence = stats.valence.rbegin()->first;
    std::size_t regular = 0;
    for (const int d : {5, 6, 7}) {
      if (const auto it = stats.valence.find(d); it != stats.valence.end()) regular += it->second;
    }
    stats.share_567 = static_cast<double>(regular) / static_cast<double>(referenced_count);
  }

  bool any = false;
  Vec3 low;
  Vec3 high;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const Vec3& p = soup.positions[v];
    if (!referenced[v] || !is_finite(p)) continue;
    low = any ? Vec3{std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)} : p;
    high = any ? Vec3{std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)} : p;
    any = true;
  }
  stats.bbox_diagonal = any ? norm(high - low) : 0.0;
}

void add_geometry(const TriangleSoup& soup, MeshStats& stats) {
  for (const Triangle& t : soup.triangles) {
    if (!well_formed(t, soup.positions.size())) continue;
    const Vec3& a = soup.positions[t[0]];
    const Vec3& b = soup.positions[t[1]];
    const Vec3& c = soup.positions[t[2]];
    if (!is_finite(a) || !is_finite(b) || !is_finite(c)) continue;
    stats.area += 0.5 * norm(cross(b - a, c - a));
    stats.volume += dot(a, cross(b, c)) / 6.0;
  }
}

}  // namespace

MeshStats compute_stats(const TriangleSoup& soup) {
  MeshStats stats;
  stats.vertices = soup.positions.size();
  stats.faces = soup.triangles.size();
  add_topology(soup, stats);
  add_geometry(soup, stats);
  ValidationReport report = validate(soup);
  stats.valid = report.valid;
  stats.problems = std::move(report.problems);
  return stats;
}

nlohmann::json to_json(const MeshStats& stats) {
  nlohmann::json valence = nlohmann::json::object();
  for (const auto& [d, count] : stats.valence) valence[std::to_string(d)] = count;
  return {
      {"vertices", stats.vertices},
      {"edges", stats.edges},
      {"faces", stats.faces},
      {"components", stats.components},
      {"euler_characteristic", stats.euler_characteristic},
      {"genus", stats.genus},
      {"genus_per_component", stats.genus_per_component},
      {"valence", valence},
      {"min_valence", stats.min_valence},
      {"max_valence", stats.max_valence},
      {"share_567", stats.share_567},
      {"bbox_diagonal", stats.bbox_diagonal},
      {"area", stats.area},
      {"volume", stats.volume},
      {"valid", stats.valid},
      {"problems", stats.problems},
  };
}

std::string to_text(const MeshStats& stats) {
  std::ostringstream out;
  const auto row = [&](const std::string& name) -> std::ostringstream& {
    out << std::left << std::setw(22) << name;
    return out;
  };
  row("vertices") << stats.vertices << "\n";
  row("edges") << stats.edges << "\n";
  row("faces") << stats.faces << "\n";
  row("components") << stats.components << "\n";
  row("euler characteristic") << stats.euler_characteristic << "\n";
  row("genus") << stats.genus;
  if (stats.components > 1) {
    out << " (";
    for (std::size_t i = 0; i < stats.genus_per_component.size(); ++i) {
      out << (i == 0 ? "" : " + ") << stats.genus_per_component[i];
    }
    out << ")";
  }
  out << "\n";
  row("valence");
  for (const auto& [d, count] : stats.valence) out << (d == stats.valence.begin()->first ? "" : " ") << d << ":" << count;
  out << "\n";
  row("min / max valence") << stats.min_valence << " / " << stats.max_valence << "\n";
  row("share 5-6-7") << std::fixed << std::setprecision(2) << 100.0 * stats.share_567 << "%\n";
  out << std::defaultfloat << std::setprecision(9);
  row("bbox diagonal") << stats.bbox_diagonal << "\n";
  row("area") << stats.area << "\n";
  row("volume") << stats.volume << "\n";
  row("valid") << (stats.valid ? "yes" : "no") << "\n";
  for (const std::string& problem : stats.problems) row("problem") << problem << "\n";
  return out.str();
}

}  // namespace mesh567
