#include "core/validate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "core/disjoint_sets.hpp"
#include "core/face_sides.hpp"
#include "core/input/input_gate.hpp"

namespace mesh567 {

namespace {

// One defect class: the description of its first occurrence and how often it occurs. Descriptions are
// built lazily because a broken multi-million-face soup may have millions of occurrences.
class Finding {
 public:
  explicit Finding(ProblemKind kind) : kind_(kind) {}
  template <typename Describe>
  void add(Describe&& describe) {
    if (count_++ == 0) first_ = describe();
  }
  std::size_t count() const { return count_; }
  void note_coincident(std::array<VertexIndex, 2> pair) { coincident_ = pair; }
  void report(ValidationReport& out) const {
    if (count_ == 0) return;
    Problem problem{kind_, first_, count_, coincident_};
    if (count_ > 1) problem.message += " (and " + std::to_string(count_ - 1) + " more like it)";
    if (coincident_) {
      problem.message += "; vertices " + std::to_string((*coincident_)[0]) + " and " + std::to_string((*coincident_)[1]) +
                         " have exactly the same position, so the soup may just be unwelded";
    }
    out.problems.push_back(problem.message);
    out.details.push_back(std::move(problem));
  }

 private:
  ProblemKind kind_;
  std::string first_;
  std::size_t count_ = 0;
  std::optional<std::array<VertexIndex, 2>> coincident_;
};

std::string describe_face(const TriangleSoup& soup, std::size_t f) {
  const Triangle& t = soup.triangles[f];
  return "face " + std::to_string(f) + " (" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
         std::to_string(t[2]) + ")";
}

std::string describe_edge(VertexIndex a, VertexIndex b) {
  return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

std::string describe_position(const Vec3& p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return out.str();
}

// The face rotated so its smallest index comes first: equal for the same face in the same orientation.
Triangle rotated_to_smallest(const Triangle& t) {
  if (t[1] < t[0] && t[1] < t[2]) return {t[1], t[2], t[0]};
  if (t[2] < t[0] && t[2] < t[1]) return {t[2], t[0], t[1]};
  return t;
}

void check_duplicates(const TriangleSoup& soup, Finding& duplicate, Finding& opposite) {
  struct Entry {
    Triangle vertices;  // sorted
    Triangle oriented;  // rotated to the smallest index
    std::uint32_t face;
  };
  std::vector<Entry> entries;
  entries.reserve(soup.triangles.size());
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    if (!well_formed(t, soup.positions.size())) continue;
    Triangle sorted = t;
    std::sort(sorted.begin(), sorted.end());
    entries.push_back({sorted, rotated_to_smallest(t), static_cast<std::uint32_t>(f)});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.vertices, a.oriented, a.face) < std::tie(b.vertices, b.oriented, b.face);
  });
  for (std::size_t i = 1; i < entries.size(); ++i) {
    const Entry& a = entries[i - 1];
    const Entry& b = entries[i];
    if (a.vertices != b.vertices) continue;
    if (a.oriented == b.oriented) {
      duplicate.add([&] { return describe_face(soup, a.face) + " and face " + std::to_string(b.face) + " are the same face"; });
    } else {
      opposite.add([&] {
        return describe_face(soup, a.face) + " and " + describe_face(soup, b.face) +
               " lie on the same three vertices with opposite orientations";
      });
    }
  }
}

// A pair of vertices at exactly the same position, when there is one among those faces reference.
std::optional<std::array<VertexIndex, 2>> coincident_vertices(const TriangleSoup& soup,
                                                                       const std::vector<bool>& referenced) {
  std::vector<VertexIndex> order;
  for (std::size_t v = 0; v < soup.positions.size(); ++v) {
    // NaN has no place in a sort order; such vertices are reported on their own.
    if (referenced[v] && is_finite(soup.positions[v])) order.push_back(static_cast<VertexIndex>(v));
  }
  const auto key = [&](VertexIndex v) {
    const Vec3& p = soup.positions[v];
    return std::tie(p.x, p.y, p.z);
  };
  std::sort(order.begin(), order.end(), [&](VertexIndex a, VertexIndex b) { return key(a) < key(b); });
  for (std::size_t i = 1; i < order.size(); ++i) {
    if (soup.positions[order[i - 1]] == soup.positions[order[i]]) {
      return std::array{std::min(order[i - 1], order[i]), std::max(order[i - 1], order[i])};
    }
  }
  return std::nullopt;
}

std::uint32_t corner_of(const TriangleSoup& soup, std::uint32_t face, VertexIndex v) {
  const Triangle& t = soup.triangles[face];
  const std::uint32_t c = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
  return 3 * face + c;
}

}  // namespace

namespace {

ValidationReport check(const TriangleSoup& soup, bool reject_slivers) {
  ValidationReport report;
  if (soup.triangles.empty()) {
    Finding empty(ProblemKind::empty);
    empty.add([] { return std::string("empty mesh: no faces"); });
    empty.report(report);
    return report;
  }
  const std::size_t vertex_count = soup.positions.size();

  Finding non_finite(ProblemKind::non_finite);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    if (!is_finite(soup.positions[v])) {
      non_finite.add([&] {
        return "vertex " + std::to_string(v) + " has a non-finite coordinate " + describe_position(soup.positions[v]);
      });
    }
  }

  const double thinnest = InputGate(soup).thinnest();

  Finding out_of_range(ProblemKind::index_out_of_range);
  Finding repeated(ProblemKind::repeated_vertex);
  Finding zero_area(ProblemKind::zero_area);
  Finding too_thin(ProblemKind::too_thin);
  std::vector<bool> referenced(vertex_count, false);
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    bool in_range = true;
    for (const VertexIndex v : t) {
      if (v >= vertex_count) {
        in_range = false;
        out_of_range.add([&] {
          return describe_face(soup, f) + " has vertex index " + std::to_string(v) + " out of range (the mesh has " +
                 std::to_string(vertex_count) + " vertices)";
        });
        break;
      }
      referenced[v] = true;
    }
    if (!in_range) continue;
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      const VertexIndex twice = t[0] == t[1] || t[0] == t[2] ? t[0] : t[1];
      repeated.add([&] { return describe_face(soup, f) + " repeats vertex " + std::to_string(twice); });
      continue;
    }
    const Vec3& a = soup.positions[t[0]];
    const Vec3 n = cross(soup.positions[t[1]] - a, soup.positions[t[2]] - a);
    if (n == Vec3{}) {
      zero_area.add([&] { return describe_face(soup, f) + " has zero area"; });
      continue;
    }
    const double longest2 = std::max({squared_norm(soup.positions[t[1]] - a), squared_norm(soup.positions[t[2]] - soup.positions[t[1]]),
                                      squared_norm(a - soup.positions[t[2]])});
    if (reject_slivers && squared_norm(n) <= (thinnest * thinnest) * longest2) {
      too_thin.add([&] {
        const double height = norm(n) / std::sqrt(longest2);
        char text[64];
        std::snprintf(text, sizeof text, "%.3g", height);
        return describe_face(soup, f) + " is degenerate: its height " + text +
               " is below 1e-10 of the mesh's coordinate range";
      });
    }
  }

  Finding duplicate(ProblemKind::duplicate_face);
  Finding opposite(ProblemKind::opposite_faces);
  check_duplicates(soup, duplicate, opposite);

  Finding boundary(ProblemKind::boundary_edge);
  Finding crowded(ProblemKind::crowded_edge);
  Finding same_direction(ProblemKind::inconsistent_orientation);
  Finding bow_tie(ProblemKind::non_manifold_vertex);
  const std::vector<FaceSide> sides = sorted_face_sides(soup);
  DisjointSets fans(3 * soup.triangles.size());
  for (std::size_t begin = 0; begin < sides.size();) {
    std::size_t end = begin + 1;
    while (end < sides.size() && sides[end].low == sides[begin].low && sides[end].high == sides[begin].high) ++end;
    const FaceSide& s = sides[begin];
    const std::size_t users = end - begin;
    if (users == 1) {
      boundary.add([&] {
        return describe_edge(s.low, s.high) + " is on the boundary: only " + describe_face(soup, s.face) +
               " uses it, so the mesh is not closed";
      });
    } else if (users > 2) {
      crowded.add([&] {
        std::string text = describe_edge(s.low, s.high) + " is shared by " + std::to_string(users) + " faces (";
        for (std::size_t i = begin; i < end; ++i) text += (i == begin ? "" : ", ") + std::to_string(sides[i].face);
        return text + ")";
      });
    } else {
      const FaceSide& t = sides[begin + 1];
      if (s.forward == t.forward) {
        same_direction.add([&] {
          return describe_edge(s.low, s.high) + " is used in the same direction by " + describe_face(soup, s.face) +
                 " and " + describe_face(soup, t.face) + ": the orientation is inconsistent";
        });
      }
      // Around each endpoint, the two faces of a manifold edge belong to one fan.
      for (const VertexIndex v : {s.low, s.high}) fans.unite(corner_of(soup, s.face, v), corner_of(soup, t.face, v));
    }
    begin = end;
  }

  std::vector<std::uint32_t> fan_count(vertex_count, 0);
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    if (!well_formed(t, vertex_count)) continue;
    for (std::uint32_t c = 0; c < 3; ++c) {
      const auto corner = static_cast<std::uint32_t>(3 * f + c);
      if (fans.find(corner) == corner) ++fan_count[t[c]];
    }
  }
  for (std::size_t v = 0; v < vertex_count; ++v) {
    if (fan_count[v] > 1) {
      bow_tie.add([&] {
        return "vertex " + std::to_string(v) + " is non-manifold: its faces form " + std::to_string(fan_count[v]) +
               " separate fans (a bow-tie)";
      });
    }
  }

  if (boundary.count() > 0) {
    if (const auto pair = coincident_vertices(soup, referenced)) boundary.note_coincident(*pair);
  }

  // ProblemKind's order: the order of the fixes.
  for (const Finding* finding : {&out_of_range, &non_finite, &repeated, &duplicate, &opposite, &boundary, &crowded,
                                 &same_direction, &bow_tie, &zero_area, &too_thin}) {
    finding->report(report);
  }

  const auto unreferenced = static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), false));
  if (unreferenced > 0) {
    const auto first = static_cast<std::size_t>(std::find(referenced.begin(), referenced.end(), false) - referenced.begin());
    report.notes.push_back(std::to_string(unreferenced) + " vertices are referenced by no face (the first is vertex " +
                           std::to_string(first) + ")");
  }
  report.valid = report.problems.empty();
  return report;
}

}  // namespace

bool repairable(ProblemKind kind) { return kind == ProblemKind::zero_area || kind == ProblemKind::too_thin; }

ValidationReport validate(const TriangleSoup& soup) { return check(soup, false); }

ValidationReport validate_input(const TriangleSoup& soup) { return check(soup, true); }

std::size_t drop_unreferenced_vertices(TriangleSoup& soup) {
  std::vector<bool> referenced(soup.positions.size(), false);
  for (const Triangle& t : soup.triangles) {
    for (const VertexIndex v : t) {
      if (v >= soup.positions.size()) {
        throw std::out_of_range("drop_unreferenced_vertices: vertex index " + std::to_string(v) + " out of range");
      }
      referenced[v] = true;
    }
  }
  std::vector<VertexIndex> renumber(soup.positions.size(), 0);
  std::size_t kept = 0;
  const bool has_colors = soup.colors.size() == soup.positions.size();
  for (std::size_t v = 0; v < soup.positions.size(); ++v) {
    if (!referenced[v]) continue;
    renumber[v] = static_cast<VertexIndex>(kept);
    soup.positions[kept] = soup.positions[v];
    if (has_colors) soup.colors[kept] = soup.colors[v];
    ++kept;
  }
  const std::size_t dropped = soup.positions.size() - kept;
  soup.positions.resize(kept);
  if (has_colors) soup.colors.resize(kept);
  for (Triangle& t : soup.triangles) {
    for (VertexIndex& v : t) v = renumber[v];
  }
  return dropped;
}

}  // namespace mesh567
