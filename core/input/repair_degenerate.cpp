#include "core/input/repair_degenerate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/input/input_gate.hpp"
#include "core/input_error.hpp"
#include "core/validate.hpp"

namespace mesh567 {
namespace {

using FaceIndex = std::uint32_t;

// (height / longest side)^2 of a face: scale-free, 0 for a flat face. A flip must raise the smaller of its
// two faces' values, which is what keeps a run of flips from cycling.
double thickness(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double longest2 = std::max({squared_norm(b - a), squared_norm(c - b), squared_norm(a - c)});
  return longest2 == 0.0 ? 0.0 : squared_norm(cross(b - a, c - a)) / (longest2 * longest2);
}

class Repair {
 public:
  Repair(TriangleSoup& soup, const std::string& name)
      : soup_(soup),
        name_(name),
        gate_(soup),
        alive_(soup.triangles.size(), true),
        moved_(soup.triangles.size(), 0.0),
        star_(soup.positions.size()),
        queued_(soup.triangles.size(), false) {
    for (FaceIndex f = 0; f < soup.triangles.size(); ++f) {
      for (const VertexIndex v : soup.triangles[f]) star_[v].push_back(f);
    }
  }

  void run(const std::vector<FaceIndex>& degenerate, RepairReport& report) {
    for (const FaceIndex f : degenerate) enqueue(f);
    // Each collapse removes a vertex and each flip raises a local minimum of thickness; the budget only
    // turns a bug into an error instead of a hang.
    const std::size_t budget = 8 * soup_.triangles.size() + 64;
    // A face no operation removes now may lose its degeneracy to its neighbours' repairs: it waits for
    // the queue to empty and is tried again, as long as the previous round did something.
    std::vector<std::pair<FaceIndex, std::string>> blocked;
    for (std::size_t done_before = 0;;) {
      while (!queue_.empty()) {
        const FaceIndex f = queue_.top();
        queue_.pop();
        queued_[f] = false;
        if (!alive_[f] || !degenerate_face(f)) continue;
        if (report.collapses + report.flips >= budget) fail(f, "the repair does not converge around it");
        if (std::optional<std::string> why = remove(f, report)) blocked.emplace_back(f, std::move(*why));
      }
      if (blocked.empty()) return;
      const std::size_t done = report.collapses + report.flips;
      if (done == done_before) {
        const auto& [f, why] = *std::min_element(blocked.begin(), blocked.end());
        fail(f, why);
      }
      done_before = done;
      for (const auto& entry : blocked) enqueue(entry.first);
      blocked.clear();
    }
  }

  double max_moved() const {
    double largest = 0.0;
    for (FaceIndex f = 0; f < alive_.size(); ++f) {
      if (alive_[f]) largest = std::max(largest, moved_[f]);
    }
    return largest;
  }

  std::vector<Triangle> live_faces() const {
    std::vector<Triangle> faces;
    for (FaceIndex f = 0; f < alive_.size(); ++f) {
      if (alive_[f]) faces.push_back(soup_.triangles[f]);
    }
    return faces;
  }

 private:
  const Vec3& at(VertexIndex v) const { return soup_.positions[v]; }

  bool degenerate_face(FaceIndex f) const {
    const Triangle& t = soup_.triangles[f];
    return gate_.rejects(at(t[0]), at(t[1]), at(t[2]));
  }

  double face_thickness(const Triangle& t) const { return thickness(at(t[0]), at(t[1]), at(t[2])); }

  void enqueue(FaceIndex f) {
    if (queued_[f]) return;
    queued_[f] = true;
    queue_.push(f);
  }

  [[noreturn]] void fail(FaceIndex f, const std::string& why) const {
    const Triangle& t = soup_.triangles[f];
    throw InputError({name_, std::nullopt, std::nullopt},
                     "face " + std::to_string(f) + " (" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                         std::to_string(t[2]) + ") is degenerate and cannot be repaired: " + why);
  }

  static std::string edge_text(VertexIndex a, VertexIndex b) {
    return "edge (" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) + ")";
  }

  // The face other than `f` on the undirected edge (a, b), and its corner opposite that edge.
  std::pair<FaceIndex, VertexIndex> across(FaceIndex f, VertexIndex a, VertexIndex b) const {
    for (const FaceIndex g : star_[a]) {
      if (g == f) continue;
      const Triangle& t = soup_.triangles[g];
      for (std::size_t c = 0; c < 3; ++c) {
        if (t[c] == b && t[(c + 1) % 3] == a) return {g, t[(c + 2) % 3]};
      }
    }
    throw std::logic_error("repair_degenerate_faces: the mesh stopped being closed");
  }

  std::vector<VertexIndex> neighbours(VertexIndex v) const {
    std::vector<VertexIndex> out;
    for (const FaceIndex f : star_[v]) {
      for (const VertexIndex w : soup_.triangles[f]) {
        if (w != v) out.push_back(w);
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // On a closed manifold a vertex has as many faces as neighbours.
  std::size_t valence(VertexIndex v) const { return star_[v].size(); }

  void unlink(VertexIndex v, FaceIndex f) { std::erase(star_[v], f); }

  // The edges of face f, (t[i], t[i + 1]) for i = 0, 1, 2, by squared length.
  struct Edge {
    VertexIndex a;
    VertexIndex b;
    VertexIndex opposite;
    double length2;
  };

  std::array<Edge, 3> edges(FaceIndex f) const {
    const Triangle& t = soup_.triangles[f];
    std::array<Edge, 3> out{};
    for (std::size_t i = 0; i < 3; ++i) {
      const VertexIndex a = t[i], b = t[(i + 1) % 3];
      out[i] = {a, b, t[(i + 2) % 3], squared_norm(at(b) - at(a))};
    }
    return out;
  }

  // Removes face f by one operation, or says why none applies now.
  std::optional<std::string> remove(FaceIndex f, RepairReport& report) {
    std::array<Edge, 3> e = edges(f);
    // Shortest first; ties broken by position in the face, so the choice depends on nothing but the face.
    std::stable_sort(e.begin(), e.end(), [](const Edge& x, const Edge& y) { return x.length2 < y.length2; });
    const double thinnest = gate_.thinnest();
    if (e[0].length2 <= thinnest * thinnest) {
      // No face with a side this short passes the gate (its height is at most that side): only collapses
      // remove it.
      std::optional<std::string> blocked;
      for (const Edge& side : e) {
        if (side.length2 > thinnest * thinnest) break;
        blocked = collapse(f, side.a, side.b, report);
        if (!blocked) return std::nullopt;
      }
      return blocked;
    }
    // A cap: the corner opposite the longest side is (nearly) on it. Flipping that side removes the face
    // without moving a vertex; a needle whose flip makes nothing thicker loses its shortest side instead.
    const std::optional<std::string> flip_blocked = flip(f, e[2], report);
    if (!flip_blocked) return std::nullopt;
    const std::optional<std::string> collapse_blocked = collapse(f, e[0].a, e[0].b, report);
    if (!collapse_blocked) return std::nullopt;
    return *flip_blocked + ", and " + *collapse_blocked;
  }

  // Collapses the edge (a, b) of face f onto its endpoint of smaller index; says why not when the
  // collapse would change the topology.
  std::optional<std::string> collapse(FaceIndex f, VertexIndex a, VertexIndex b, RepairReport& report) {
    const VertexIndex keep = std::min(a, b), gone = std::max(a, b);
    const Triangle& t = soup_.triangles[f];
    const VertexIndex x = t[0] != a && t[0] != b ? t[0] : (t[1] != a && t[1] != b ? t[1] : t[2]);
    const auto [g, y] = across(f, a, b);
    const std::vector<VertexIndex> na = neighbours(a), nb = neighbours(b);
    std::vector<VertexIndex> common;
    std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
    const std::string what = "collapsing its " + edge_text(a, b);
    if (common.size() != 2) {
      return what + " would break the link condition (its endpoints have " + std::to_string(common.size()) +
             " common neighbours, not 2), changing the topology";
    }
    for (const VertexIndex o : {x, y}) {
      if (valence(o) <= 3) {
        return what + " would leave vertex " + std::to_string(o) + " with valence 2, changing the topology";
      }
    }
    double moved = std::max(moved_[f], moved_[g]);
    for (const FaceIndex h : star_[gone]) moved = std::max(moved, moved_[h]);
    moved += norm(at(a) - at(b));
    for (const FaceIndex dead : {f, g}) {
      alive_[dead] = false;
      for (const VertexIndex v : soup_.triangles[dead]) unlink(v, dead);
    }
    for (const FaceIndex h : star_[gone]) {
      std::replace(soup_.triangles[h].begin(), soup_.triangles[h].end(), gone, keep);
      moved_[h] = moved;
      star_[keep].push_back(h);
    }
    star_[gone].clear();
    std::sort(star_[keep].begin(), star_[keep].end());
    for (const FaceIndex h : star_[keep]) enqueue(h);
    ++report.collapses;
    return std::nullopt;
  }

  // Flips the side (a, b) of face f = (a, b, c): faces (a, b, c) and (b, a, d) become (a, d, c) and
  // (b, c, d). Says why not when it would make the mesh non-simplicial, leave a vertex of valence 2, or
  // not raise the thinner face's thickness.
  std::optional<std::string> flip(FaceIndex f, const Edge& side, RepairReport& report) {
    const VertexIndex a = side.a, b = side.b, c = side.opposite;
    const auto [g, d] = across(f, a, b);
    const std::string what = "flipping its longest side, " + edge_text(a, b) + ",";
    const std::vector<VertexIndex> nc = neighbours(c);
    if (c == d || std::binary_search(nc.begin(), nc.end(), d)) {
      return what + " is blocked: " + edge_text(c, d) + " exists already";
    }
    for (const VertexIndex v : {a, b}) {
      if (valence(v) <= 3) return what + " is blocked: vertex " + std::to_string(v) + " would have valence 2";
    }
    const Triangle first{a, d, c}, second{b, c, d};
    const double before = std::min(face_thickness(soup_.triangles[f]), face_thickness(soup_.triangles[g]));
    if (std::min(face_thickness(first), face_thickness(second)) <= before) {
      return what + " makes no face thicker";
    }
    // The removed cap's height over its longest side: how far the new sides a-c and c-b lie from the old a-b.
    const double height = norm(cross(at(b) - at(a), at(c) - at(a))) / std::sqrt(side.length2);
    const double moved = std::max(moved_[f], moved_[g]) + 2.0 * height;
    soup_.triangles[f] = first;
    soup_.triangles[g] = second;
    moved_[f] = moved_[g] = moved;
    unlink(a, g);
    unlink(b, f);
    star_[c].push_back(g);
    star_[d].push_back(f);
    std::sort(star_[c].begin(), star_[c].end());
    std::sort(star_[d].begin(), star_[d].end());
    enqueue(f);
    enqueue(g);
    ++report.flips;
    return std::nullopt;
  }

  TriangleSoup& soup_;
  const std::string& name_;
  InputGate gate_;
  std::vector<bool> alive_;
  std::vector<double> moved_;
  std::vector<std::vector<FaceIndex>> star_;
  std::vector<bool> queued_;
  std::priority_queue<FaceIndex, std::vector<FaceIndex>, std::greater<>> queue_;
};

}  // namespace

RepairReport repair_degenerate_faces(TriangleSoup& soup, const std::string& name) {
  const ValidationReport validation = validate(soup);
  for (const Problem& problem : validation.details) {
    if (!repairable(problem.kind)) {
      throw std::invalid_argument("repair_degenerate_faces needs a closed, oriented manifold: " + problem.message);
    }
  }
  RepairReport report;
  report.faces_before = report.faces_after = soup.triangles.size();
  const InputGate gate(soup);
  std::vector<FaceIndex> degenerate;
  for (FaceIndex f = 0; f < soup.triangles.size(); ++f) {
    const Triangle& t = soup.triangles[f];
    if (gate.rejects(soup.positions[t[0]], soup.positions[t[1]], soup.positions[t[2]])) degenerate.push_back(f);
  }
  if (degenerate.empty()) return report;

  Repair repair(soup, name);
  repair.run(degenerate, report);
  report.max_distance = repair.max_moved();
  soup.triangles = repair.live_faces();
  drop_unreferenced_vertices(soup);
  report.faces_after = soup.triangles.size();
  return report;
}

}  // namespace mesh567
