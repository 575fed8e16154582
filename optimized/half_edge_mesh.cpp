#include "optimized/half_edge_mesh.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

#include "optimized/check.hpp"

namespace mesh567::optimized {

HalfEdgeMesh HalfEdgeMesh::from_soup(const TriangleSoup& soup) {
  const std::size_t n = soup.positions.size();
  const std::size_t corners = 3 * soup.triangles.size();
  // Corners grouped by the vertex they leave (CSR), so that each directed edge finds its twin among
  // the few corners leaving its tip.
  std::vector<Index> offset(n + 1, 0);
  for (const Triangle& t : soup.triangles) {
    for (const VertexIndex v : t) {
      if (v >= n) throw std::invalid_argument("from_soup: vertex index out of range");
      ++offset[v + 1];
    }
  }
  for (std::size_t v = 0; v < n; ++v) offset[v + 1] += offset[v];
  std::vector<Index> fill(offset.begin(), offset.end() - 1);
  std::vector<Index> by_tail(corners);
  for (std::size_t c = 0; c < corners; ++c) by_tail[fill[soup.triangles[c / 3][c % 3]]++] = static_cast<Index>(c);

  const auto tail_of = [&](Index c) { return soup.triangles[c / 3][c % 3]; };
  const auto tip_of = [&](Index c) { return soup.triangles[c / 3][(c % 3 + 1) % 3]; };
  // The unique corner leaving `from` towards `to`, kInvalid when there is none or more than one.
  const auto find_corner = [&](VertexIndex from, VertexIndex to) {
    Index found = kInvalid;
    for (Index k = offset[from]; k < offset[from + 1]; ++k) {
      if (tip_of(by_tail[k]) != to) continue;
      if (found != kInvalid) return kInvalid - 1;
      found = by_tail[k];
    }
    return found;
  };

  std::vector<Index> corner_halfedge(corners, kInvalid);
  Index edges = 0;
  for (std::size_t v = 0; v < n; ++v) {
    for (Index k = offset[v]; k < offset[v + 1]; ++k) {
      const Index c = by_tail[k];
      const VertexIndex b = tip_of(c);
      if (b < v) continue;
      const Index forward = find_corner(static_cast<VertexIndex>(v), b);
      const Index backward = find_corner(b, static_cast<VertexIndex>(v));
      if (forward != c || backward == kInvalid || backward == kInvalid - 1) {
        throw std::invalid_argument("from_soup: edge (" + std::to_string(v) + ", " + std::to_string(b) +
                                    ") is not shared by exactly two oppositely oriented faces");
      }
      corner_halfedge[c] = 2 * edges;
      corner_halfedge[backward] = 2 * edges + 1;
      ++edges;
    }
  }

  HalfEdgeMesh mesh;
  mesh.positions_ = soup.positions;
  mesh.he_next_.assign(2 * std::size_t{edges}, kInvalid);
  mesh.he_vertex_.assign(2 * std::size_t{edges}, kInvalid);
  mesh.he_face_.assign(2 * std::size_t{edges}, kInvalid);
  mesh.v_halfedge_.assign(n, kInvalid);
  mesh.f_halfedge_.assign(soup.triangles.size(), kInvalid);
  for (Index c = 0; c < corners; ++c) {
    const Index h = corner_halfedge[c];
    if (h == kInvalid) {
      throw std::invalid_argument("from_soup: edge (" + std::to_string(tail_of(c)) + ", " +
                                  std::to_string(tip_of(c)) + ") has no twin");
    }
    const Index f = c / 3;
    mesh.he_next_[h] = corner_halfedge[3 * f + (c % 3 + 1) % 3];
    mesh.he_vertex_[h] = tip_of(c);
    mesh.he_face_[h] = f;
    mesh.f_halfedge_[f] = h;
    mesh.v_halfedge_[tail_of(c)] = h;
  }
  mesh.live_vertices_ = static_cast<Index>(n);
  mesh.live_edges_ = edges;
  mesh.live_faces_ = static_cast<Index>(soup.triangles.size());
  if (const std::string problem = mesh.validate(); !problem.empty()) {
    throw std::invalid_argument("from_soup: " + problem);
  }
  return mesh;
}

HalfEdgeMesh HalfEdgeMesh::assemble(std::vector<Vec3> positions, IndexArray he_next, IndexArray he_vertex,
                                    IndexArray he_face, IndexArray v_halfedge, IndexArray f_halfedge) {
  const auto live_vertices = static_cast<Index>(
      std::count_if(v_halfedge.begin(), v_halfedge.end(), [](Index h) { return h != kInvalid; }));
  const auto live_faces = static_cast<Index>(
      std::count_if(f_halfedge.begin(), f_halfedge.end(), [](Index h) { return h != kInvalid; }));
  Index live_edges = 0;
  for (std::size_t h = 0; h < he_face.size(); h += 2) live_edges += he_face[h] != kInvalid ? 1U : 0U;
  return assemble(std::move(positions), std::move(he_next), std::move(he_vertex), std::move(he_face),
                  std::move(v_halfedge), std::move(f_halfedge), live_vertices, live_edges, live_faces);
}

HalfEdgeMesh HalfEdgeMesh::assemble(std::vector<Vec3> positions, IndexArray he_next, IndexArray he_vertex,
                                    IndexArray he_face, IndexArray v_halfedge, IndexArray f_halfedge,
                                    Index live_vertices, Index live_edges, Index live_faces) {
  HalfEdgeMesh mesh;
  mesh.positions_ = std::move(positions);
  mesh.he_next_ = std::move(he_next);
  mesh.he_vertex_ = std::move(he_vertex);
  mesh.he_face_ = std::move(he_face);
  mesh.v_halfedge_ = std::move(v_halfedge);
  mesh.f_halfedge_ = std::move(f_halfedge);
  mesh.live_vertices_ = live_vertices;
  mesh.live_edges_ = live_edges;
  mesh.live_faces_ = live_faces;
  mesh.check_whole("assemble");
  return mesh;
}

TriangleSoup HalfEdgeMesh::to_soup() const {
  TriangleSoup soup;
  std::vector<Index> renumbered(vertex_slots(), kInvalid);
  soup.positions.reserve(live_vertices_);
  for (Index v = 0; v < vertex_slots(); ++v) {
    if (!vertex_live(v)) continue;
    renumbered[v] = static_cast<Index>(soup.positions.size());
    soup.positions.push_back(positions_[v]);
  }
  // Every face is listed once, from its smallest corner, and renumbering keeps the order: emitting by
  // ascending smallest corner and then ascending second corner is the lexicographic order.
  soup.triangles.reserve(live_faces_);
  std::vector<std::pair<Index, Index>> rest;
  for (Index a = 0; a < vertex_slots(); ++a) {
    if (!vertex_live(a)) continue;
    rest.clear();
    const Index start = out(a);
    Index h = start;
    do {
      const Index b = tip(h);
      const Index c = opposite(h);
      if (a < b && a < c) rest.emplace_back(b, c);
      h = rotate(h);
    } while (h != start);
    std::sort(rest.begin(), rest.end());
    for (const auto& [b, c] : rest) soup.triangles.push_back({renumbered[a], renumbered[b], renumbered[c]});
  }
  return soup;
}

Index HalfEdgeMesh::valence(Index v) const {
  const Index start = out(v);
  Index count = 0;
  Index h = start;
  do {
    ++count;
    h = rotate(h);
  } while (h != start);
  return count;
}

std::vector<Index> HalfEdgeMesh::valences() const {
  std::vector<Index> count(vertex_slots(), 0);
  // On a simplicial mesh a vertex's valence is its number of incoming half-edges.
  for (Index h = 0; h < halfedge_slots(); ++h) {
    if (he_face_[h] != kInvalid) ++count[he_vertex_[h]];
  }
  return count;
}

Index HalfEdgeMesh::find_halfedge(Index a, Index b) const {
  const Index start = out(a);
  Index h = start;
  do {
    if (tip(h) == b) return h;
    h = rotate(h);
  } while (h != start);
  return kInvalid;
}

void HalfEdgeMesh::reserve_more(std::size_t vertices, std::size_t edges, std::size_t faces) {
  positions_.reserve(positions_.size() + vertices);
  v_halfedge_.reserve(v_halfedge_.size() + vertices);
  he_next_.reserve(he_next_.size() + 2 * edges);
  he_vertex_.reserve(he_vertex_.size() + 2 * edges);
  he_face_.reserve(he_face_.size() + 2 * edges);
  f_halfedge_.reserve(f_halfedge_.size() + faces);
}

Index HalfEdgeMesh::add_vertex(const Vec3& p) {
  positions_.push_back(p);
  v_halfedge_.push_back(kInvalid);
  ++live_vertices_;
  return vertex_slots() - 1;
}

Index HalfEdgeMesh::new_edge() {
  he_next_.insert(he_next_.end(), 2, kInvalid);
  he_vertex_.insert(he_vertex_.end(), 2, kInvalid);
  he_face_.insert(he_face_.end(), 2, kInvalid);
  ++live_edges_;
  return edge_slots() - 1;
}

Index HalfEdgeMesh::new_face() {
  f_halfedge_.push_back(kInvalid);
  ++live_faces_;
  return face_slots() - 1;
}

void HalfEdgeMesh::check_whole(const char* what) const {
  if constexpr (!kChecks) return;
  if (const std::string problem = validate(); !problem.empty()) {
    throw std::logic_error(std::string("optimized: after ") + what + ": " + problem);
  }
}

void HalfEdgeMesh::check_after_mutation(const char* what) {
  if constexpr (!kChecks) return;
  // validate() is O(V + F): after every mutation of a small mesh (what tests and fuzzers make), and
  // after the 1st, 2nd, 4th, 8th ... of a large one, so that checked runs stay O(n log n) overall.
  ++mutations_;
  const bool small = he_next_.size() <= kCheckEveryMutationUpTo;
  if (small || (mutations_ & (mutations_ - 1)) == 0) check_whole(what);
}

// ---- flip ----------------------------------------------------------------------------------------------

bool HalfEdgeMesh::can_flip(Index e) const {
  if (e >= edge_slots() || !edge_live(e)) return false;
  const Index h = edge_halfedge(e);
  const Index o1 = opposite(h);
  const Index o2 = opposite(twin(h));
  if (o1 == o2 || find_halfedge(o1, o2) != kInvalid) return false;
  return valence(tail(h)) > 3 && valence(tip(h)) > 3;
}

void HalfEdgeMesh::flip(Index e) {
  MESH567_OPT_ASSERT(can_flip(e), "flip of an edge that cannot flip");
  const Index h = edge_halfedge(e);
  const Index t = twin(h);
  const Index a1 = next(h);  // y -> o1
  const Index a2 = next(a1);  // o1 -> x
  const Index b1 = next(t);  // x -> o2
  const Index b2 = next(b1);  // o2 -> y
  const Index fa = face(h);
  const Index fb = face(t);
  const Index x = tip(a2);
  const Index y = tip(a1 ^ 1U);
  const Index o1 = tip(a1);
  const Index o2 = tip(b1);

  he_vertex_[h] = o1;
  he_vertex_[t] = o2;
  he_next_[a2] = b1;
  he_next_[b1] = h;
  he_next_[h] = a2;
  he_next_[b2] = a1;
  he_next_[a1] = t;
  he_next_[t] = b2;
  he_face_[b1] = fa;
  he_face_[a1] = fb;
  f_halfedge_[fa] = h;
  f_halfedge_[fb] = t;
  v_halfedge_[x] = b1;
  v_halfedge_[y] = a1;
  check_after_mutation("flip");
}

// ---- collapse ------------------------------------------------------------------------------------------

bool HalfEdgeMesh::can_collapse(Index h) const {
  if (h >= halfedge_slots() || !edge_live(edge(h))) return false;
  const Index r = tail(h);
  const Index s = tip(h);
  const Index o1 = opposite(h);
  const Index o2 = opposite(twin(h));
  if (o1 == o2) return false;
  Index common = 0;
  const Index start = out(r);
  Index g = start;
  do {
    if (find_halfedge(s, tip(g)) != kInvalid) ++common;
    g = rotate(g);
  } while (g != start);
  if (common != 2) return false;
  return valence(r) + valence(s) >= 7 && valence(o1) >= 4 && valence(o2) >= 4;
}

void HalfEdgeMesh::collapse(Index h) {
  MESH567_OPT_ASSERT(can_collapse(h), "collapse violating the link condition");
  const Index t = twin(h);
  const Index r = tail(h);
  const Index s = tip(h);
  const Index h1 = next(h);   // s -> o1, kept
  const Index h2 = next(h1);  // o1 -> r, deleted
  const Index t1 = next(t);   // r -> o2, deleted
  const Index t2 = next(t1);  // o2 -> s, kept
  const Index o1 = tip(h1);
  const Index o2 = tip(t1);

  // Every surviving edge of r now ends at s.
  const Index start = out(r);
  Index g = start;
  do {
    he_vertex_[g ^ 1U] = s;
    g = rotate(g);
  } while (g != start);

  // h1 takes the place of r -> o1 in the face beyond it, t2 the place of o2 -> r.
  const Index ra = twin(h2);
  const Index fa = face(ra);
  const Index a1 = next(ra);
  const Index a2 = next(a1);
  he_next_[a2] = h1;
  he_next_[h1] = a1;
  he_face_[h1] = fa;
  f_halfedge_[fa] = h1;

  const Index dr = twin(t1);
  const Index fd = face(dr);
  const Index d1 = next(dr);
  const Index d2 = next(d1);
  he_next_[d2] = t2;
  he_next_[t2] = d1;
  he_face_[t2] = fd;
  f_halfedge_[fd] = t2;

  f_halfedge_[face(h)] = kInvalid;
  f_halfedge_[face(t)] = kInvalid;
  for (const Index dead : {edge(h), edge(h2), edge(t1)}) {
    for (const Index d : {2 * dead, 2 * dead + 1}) {
      he_face_[d] = kInvalid;
      he_next_[d] = kInvalid;
      he_vertex_[d] = kInvalid;
    }
  }
  v_halfedge_[r] = kInvalid;
  v_halfedge_[s] = h1;
  v_halfedge_[o1] = h1 ^ 1U;
  v_halfedge_[o2] = t2;
  --live_vertices_;
  live_faces_ -= 2;
  live_edges_ -= 3;
  check_after_mutation("collapse");
}

// ---- vertex split --------------------------------------------------------------------------------------

bool HalfEdgeMesh::can_split_vertex(Index first, Index last) const {
  if (first >= halfedge_slots() || last >= halfedge_slots()) return false;
  if (!edge_live(edge(first)) || !edge_live(edge(last)) || first == last) return false;
  if (tail(first) != tail(last)) return false;
  const Index ring = valence(tail(first));
  Index sectors = 0;
  for (Index g = first; g != last; g = rotate(g)) ++sectors;
  return sectors >= 2 && sectors + 1 <= ring;
}

Index HalfEdgeMesh::split_vertex(Index first, Index last) {
  MESH567_OPT_ASSERT(can_split_vertex(first, last), "illegal vertex split");
  const Index p = tail(first);
  const Vec3 at = positions_[p];  // a copy: add_vertex may reallocate
  const Index u = add_vertex(at);

  // The spokes g_j = p -> A_j, j = 0 .. m, bound the faces (p, A_j, A_j+1) that move to u; the inner
  // ones now leave u. (Walking them reads only next, which this does not change.)
  Index before_last = first;  // g_m-1
  for (Index g = rotate(first); g != last; g = rotate(g)) {
    he_vertex_[g ^ 1U] = u;
    before_last = g;
  }

  const Index e0 = new_edge();  // u - A_0
  const Index em = new_edge();  // u - A_m
  const Index ep = new_edge();  // p - u
  const Index n0 = 2 * e0;      // u -> A_0
  const Index nm = 2 * em;      // u -> A_m
  const Index np = 2 * ep;      // p -> u
  he_vertex_[n0] = tip(first);
  he_vertex_[n0 + 1] = u;
  he_vertex_[nm] = tip(last);
  he_vertex_[nm + 1] = u;
  he_vertex_[np] = u;
  he_vertex_[np + 1] = p;

  const Index f0 = face(first);
  const Index l0 = next(first);
  he_next_[n0] = l0;
  he_next_[prev(first)] = n0;  // A_1 -> u closes (u, A_0, A_1)
  he_face_[n0] = f0;
  f_halfedge_[f0] = l0;

  const Index flast = face(before_last);
  const Index llast = next(before_last);  // A_m-1 -> A_m
  const Index back = next(llast);           // A_m -> p, moves to (p, u, A_m)
  he_next_[llast] = nm + 1;
  he_next_[nm + 1] = before_last;
  he_face_[nm + 1] = flast;
  f_halfedge_[flast] = llast;

  const Index g0 = first;
  const Index fp0 = new_face();
  he_next_[g0] = n0 + 1;
  he_next_[n0 + 1] = np + 1;
  he_next_[np + 1] = g0;
  he_face_[g0] = fp0;
  he_face_[n0 + 1] = fp0;
  he_face_[np + 1] = fp0;
  f_halfedge_[fp0] = g0;

  const Index fp1 = new_face();
  he_next_[np] = nm;
  he_next_[nm] = back;
  he_next_[back] = np;
  he_face_[np] = fp1;
  he_face_[nm] = fp1;
  he_face_[back] = fp1;
  f_halfedge_[fp1] = np;

  v_halfedge_[p] = g0;
  v_halfedge_[u] = n0;
  check_after_mutation("split_vertex");
  return u;
}

// ---- star replacement ----------------------------------------------------------------------------------

namespace {

std::vector<Index> link_walk(const HalfEdgeMesh& mesh, Index link_start) {
  std::vector<Index> spokes;
  Index g = link_start;
  do {
    spokes.push_back(g);
    g = mesh.rotate(g);
  } while (g != link_start);
  return spokes;
}

}  // namespace

Index HalfEdgeMesh::split_edge(Index h, const Vec3& p) {
  const Index x = tail(h);
  const Index y = tip(h);
  const Index c = opposite(h);
  const Index d = opposite(twin(h));
  // x's star with its two faces on (x, y) halved: a disk on x's link, so replace_star builds it.
  const Index n = add_vertex(p);
  std::vector<Triangle> star;
  Index g = h;
  do {
    if (g == h) {
      star.push_back({x, n, c});
      star.push_back({n, y, c});
    } else if (opposite(g) == y) {
      star.push_back({y, n, d});
      star.push_back({n, x, d});
    } else {
      star.push_back({x, tip(g), opposite(g)});
    }
    g = rotate(g);
  } while (g != h);
  replace_star(h, star);
  return n;
}

bool HalfEdgeMesh::can_replace_star(Index link_start, std::span<const Triangle> triangles) const {
  if (link_start >= halfedge_slots() || !edge_live(edge(link_start)) || triangles.empty()) return false;
  const Index v = tail(link_start);
  const std::vector<Index> spokes = link_walk(*this, link_start);
  const std::size_t n = spokes.size();
  const auto link_position = [&](Index x) -> std::size_t {
    for (std::size_t i = 0; i < n; ++i) {
      if (tip(spokes[i]) == x) return i;
    }
    return n;
  };
  std::vector<std::pair<Index, Index>> directed;
  std::vector<Index> inner_vertices;
  for (const Triangle& t : triangles) {
    for (std::size_t k = 0; k < 3; ++k) {
      const Index a = t[k];
      const Index b = t[(k + 1) % 3];
      if (a == b || a >= vertex_slots()) return false;
      if (a != v && link_position(a) == n) {
        if (vertex_live(a)) return false;
        inner_vertices.push_back(a);
      }
      directed.emplace_back(a, b);
    }
  }
  if (std::find(inner_vertices.begin(), inner_vertices.end(), v) == inner_vertices.end()) inner_vertices.push_back(v);
  std::sort(directed.begin(), directed.end());
  if (std::adjacent_find(directed.begin(), directed.end()) != directed.end()) return false;
  std::size_t inner_edges = 0;
  std::size_t link_edges = 0;
  for (const auto& [a, b] : directed) {
    const std::size_t ia = link_position(a);
    const std::size_t ib = link_position(b);
    const bool forward_link = ia < n && ib < n && (ia + 1) % n == ib;
    const bool backward_link = ia < n && ib < n && (ib + 1) % n == ia;
    if (forward_link) {
      ++link_edges;
      continue;
    }
    if (backward_link) return false;
    if (!std::binary_search(directed.begin(), directed.end(), std::pair{b, a})) return false;
    if (ia < n && ib < n && find_halfedge(a, b) != kInvalid) return false;
    ++inner_edges;
  }
  std::sort(inner_vertices.begin(), inner_vertices.end());
  inner_vertices.erase(std::unique(inner_vertices.begin(), inner_vertices.end()), inner_vertices.end());
  // A triangulated disk with the n link vertices on its boundary: V_inner - E_inner + F = 1.
  const auto euler = static_cast<long>(inner_vertices.size()) - static_cast<long>(inner_edges / 2) +
                     static_cast<long>(triangles.size());
  return link_edges == n && euler == 1;
}

std::vector<Index> HalfEdgeMesh::replace_star(Index link_start, std::span<const Triangle> triangles) {
  MESH567_OPT_ASSERT(can_replace_star(link_start, triangles), "illegal star replacement");
  const std::vector<Index> spokes = link_walk(*this, link_start);
  const std::size_t n = spokes.size();
  std::vector<Index> link(n);
  std::vector<Index> rim(n);  // x_i -> x_i+1, inside the star
  std::vector<Index> free_faces(n);
  std::vector<Index> free_edges(n);
  for (std::size_t i = 0; i < n; ++i) {
    link[i] = tip(spokes[i]);
    rim[i] = next(spokes[i]);
    free_faces[i] = face(spokes[i]);
    free_edges[i] = edge(spokes[i]);
  }
  for (const Index e : free_edges) {
    for (const Index d : {2 * e, 2 * e + 1}) {
      he_face_[d] = kInvalid;
      he_next_[d] = kInvalid;
      he_vertex_[d] = kInvalid;
    }
  }
  for (const Index f : free_faces) f_halfedge_[f] = kInvalid;
  live_faces_ -= static_cast<Index>(n);
  live_edges_ -= static_cast<Index>(n);

  std::size_t faces_reused = 0;
  std::size_t edges_reused = 0;
  // Directed edges seen once so far, waiting for their twin: (from, to) -> half-edge from -> to.
  std::vector<std::pair<std::pair<Index, Index>, Index>> pending;
  const auto halfedge_for = [&](Index a, Index b) -> Index {
    for (std::size_t i = 0; i < n; ++i) {
      if (link[i] == a && link[(i + 1) % n] == b) return rim[i];
    }
    for (auto it = pending.begin(); it != pending.end(); ++it) {
      if (it->first == std::pair{a, b}) {
        const Index h = it->second;
        pending.erase(it);
        return h;
      }
    }
    Index e = 0;
    if (edges_reused < n) {
      e = free_edges[edges_reused++];
      ++live_edges_;
    } else {
      e = new_edge();
    }
    he_vertex_[2 * e] = b;
    he_vertex_[2 * e + 1] = a;
    pending.push_back({{b, a}, 2 * e + 1});
    return 2 * e;
  };

  std::vector<Index> faces;
  faces.reserve(triangles.size());
  for (const Triangle& t : triangles) {
    Index f = 0;
    if (faces_reused < n) {
      f = free_faces[faces_reused++];
      ++live_faces_;
    } else {
      f = new_face();
    }
    const std::array<Index, 3> hs{halfedge_for(t[0], t[1]), halfedge_for(t[1], t[2]), halfedge_for(t[2], t[0])};
    for (std::size_t k = 0; k < 3; ++k) {
      he_next_[hs[k]] = hs[(k + 1) % 3];
      he_face_[hs[k]] = f;
      v_halfedge_[t[k]] = hs[k];
    }
    f_halfedge_[f] = hs[0];
    faces.push_back(f);
  }
  check_after_mutation("replace_star");
  return faces;
}

// ---- compaction ----------------------------------------------------------------------------------------

Compaction HalfEdgeMesh::compact() {
  Compaction map;
  map.vertices.assign(vertex_slots(), kInvalid);
  map.edges.assign(edge_slots(), kInvalid);
  map.faces.assign(face_slots(), kInvalid);
  Index count = 0;
  for (Index v = 0; v < vertex_slots(); ++v) {
    if (vertex_live(v)) map.vertices[v] = count++;
  }
  count = 0;
  for (Index e = 0; e < edge_slots(); ++e) {
    if (edge_live(e)) map.edges[e] = count++;
  }
  count = 0;
  for (Index f = 0; f < face_slots(); ++f) {
    if (face_live(f)) map.faces[f] = count++;
  }
  const auto halfedge = [&](Index h) { return 2 * map.edges[h >> 1U] + (h & 1U); };

  std::vector<Vec3> positions(live_vertices_);
  IndexArray v_halfedge(live_vertices_);
  for (Index v = 0; v < vertex_slots(); ++v) {
    if (map.vertices[v] == kInvalid) continue;
    positions[map.vertices[v]] = positions_[v];
    v_halfedge[map.vertices[v]] = halfedge(v_halfedge_[v]);
  }
  IndexArray he_next(2 * std::size_t{live_edges_});
  IndexArray he_vertex(he_next.size());
  IndexArray he_face(he_next.size());
  for (Index h = 0; h < halfedge_slots(); ++h) {
    if (map.edges[h >> 1U] == kInvalid) continue;
    const Index to = halfedge(h);
    he_next[to] = halfedge(he_next_[h]);
    he_vertex[to] = map.vertices[he_vertex_[h]];
    he_face[to] = map.faces[he_face_[h]];
  }
  IndexArray f_halfedge(live_faces_);
  for (Index f = 0; f < face_slots(); ++f) {
    if (map.faces[f] != kInvalid) f_halfedge[map.faces[f]] = halfedge(f_halfedge_[f]);
  }
  positions_ = std::move(positions);
  v_halfedge_ = std::move(v_halfedge);
  he_next_ = std::move(he_next);
  he_vertex_ = std::move(he_vertex);
  he_face_ = std::move(he_face);
  f_halfedge_ = std::move(f_halfedge);
  check_whole("compact");
  return map;
}

// ---- validation ----------------------------------------------------------------------------------------

std::string HalfEdgeMesh::validate() const {
  const auto str = [](Index i) { return std::to_string(i); };
  const std::size_t hs = he_next_.size();
  if (he_vertex_.size() != hs || he_face_.size() != hs || hs % 2 != 0) return "half-edge arrays disagree in size";
  if (positions_.size() != v_halfedge_.size()) return "position and vertex arrays disagree in size";
  Index live_halfedges = 0;
  for (Index h = 0; h < hs; ++h) {
    const bool live = he_face_[h] != kInvalid;
    if (live != (he_face_[h ^ 1U] != kInvalid)) return "half-edge " + str(h) + " is live but its twin is not";
    if (!live) continue;
    ++live_halfedges;
    const Index n = he_next_[h];
    if (n >= hs || he_face_[n] == kInvalid) return "half-edge " + str(h) + " has a dead or missing next";
    if (he_next_[n] >= hs || he_next_[he_next_[n]] != h) return "face of half-edge " + str(h) + " is not a triangle";
    if (he_face_[n] != he_face_[h]) return "half-edge " + str(h) + " and its next disagree on the face";
    const Index f = he_face_[h];
    if (f >= f_halfedge_.size() || f_halfedge_[f] == kInvalid) return "half-edge " + str(h) + " has a dead face";
    const Index v = he_vertex_[h];
    if (v >= v_halfedge_.size() || v_halfedge_[v] == kInvalid) return "half-edge " + str(h) + " points to a dead vertex";
    if (he_vertex_[h ^ 1U] == v) return "edge " + str(h >> 1U) + " is a loop";
  }
  Index faces = 0;
  for (Index f = 0; f < f_halfedge_.size(); ++f) {
    const Index h = f_halfedge_[f];
    if (h == kInvalid) continue;
    ++faces;
    if (h >= hs || he_face_[h] != f) return "face " + str(f) + " has a half-edge of another face";
    const Index a = he_vertex_[h];
    const Index b = he_vertex_[he_next_[h]];
    const Index c = he_vertex_[he_next_[he_next_[h]]];
    if (a == b || b == c || c == a) return "face " + str(f) + " repeats a vertex";
  }
  if (faces != live_faces_) return "live face count " + str(live_faces_) + " but " + str(faces) + " faces";
  if (live_halfedges / 2 != live_edges_) return "live edge count " + str(live_edges_) + " but " + str(live_halfedges / 2) + " edges";

  // Each vertex's outgoing half-edges must form one cycle under rotate (a disk), and together the cycles
  // must cover every half-edge, otherwise some vertex is pinched (a bow tie).
  std::vector<Index> seen(v_halfedge_.size(), kInvalid);
  Index vertices = 0;
  Index covered = 0;
  for (Index v = 0; v < v_halfedge_.size(); ++v) {
    const Index start = v_halfedge_[v];
    if (start == kInvalid) continue;
    ++vertices;
    if (start >= hs || he_face_[start] == kInvalid || he_vertex_[start ^ 1U] != v) {
      return "vertex " + str(v) + " has a half-edge that does not leave it";
    }
    Index h = start;
    Index fan = 0;
    do {
      if (he_vertex_[h ^ 1U] != v) return "fan of vertex " + str(v) + " leaves the vertex";
      const Index w = he_vertex_[h];
      if (seen[w] == v) return "vertices " + str(v) + " and " + str(w) + " share two edges";
      seen[w] = v;
      if (++fan > live_halfedges) return "fan of vertex " + str(v) + " does not close";
      h = he_next_[he_next_[h]] ^ 1U;
    } while (h != start);
    if (fan < 3) return "vertex " + str(v) + " has valence " + str(fan);
    covered += fan;
  }
  if (vertices != live_vertices_) return "live vertex count " + str(live_vertices_) + " but " + str(vertices) + " vertices";
  if (covered != live_halfedges) return "some vertex has more than one fan (non-manifold)";
  return {};
}

}  // namespace mesh567::optimized
