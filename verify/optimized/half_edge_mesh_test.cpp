// The flat-array half-edge mesh against OpenMesh: the same soup gives the same soup back; can_flip and
// can_collapse agree with OpenMesh's is_flip_ok and is_collapse_ok on every half-edge; random sequences
// of legal flips and collapses leave both meshes with the same faces and validate() clean after every
// step; vertex splits change valences exactly as documented; compact() keeps the soup; validate()
// reports broken references.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>


#include "optimized/half_edge_mesh.hpp"
#include "reference/openmesh_mesh.hpp"
#include "verify/optimized/differential.hpp"
#include "verify/support/closed_mesh_generators.hpp"
#include "verify/support/mesh_invariants.hpp"

namespace mesh567::optimized {
namespace {

using RefMesh = reference::Mesh;

RefMesh::HalfedgeHandle reference_halfedge(const RefMesh& mesh, const HalfEdgeMesh& m, Index h) {
  return mesh.find_halfedge(RefMesh::VertexHandle(static_cast<int>(m.tail(h))),
                            RefMesh::VertexHandle(static_cast<int>(m.tip(h))));
}

long euler(const HalfEdgeMesh& m) {
  return static_cast<long>(m.live_vertices()) - static_cast<long>(m.live_edges()) + static_cast<long>(m.live_faces());
}

RC_GTEST_PROP(HalfEdgeMesh, SoupRoundTripMatchesReference, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(30), verify::any_mesh());
  const HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(input);
  RC_ASSERT(mesh.validate() == "");
  RC_ASSERT(verify::first_difference(mesh.to_soup(), reference::to_soup(reference::to_openmesh(input))) == "");
  RC_ASSERT(2 * mesh.live_edges() == 3 * mesh.live_faces());
}

// OpenMesh accepts collapses on a tetrahedron (leaving two faces on the same three vertices), which
// can_collapse refuses, so the comparison runs on connected closed meshes larger than that.
RC_GTEST_PROP(HalfEdgeMesh, PredicatesAgreeWithOpenMesh, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(30), verify::closed_mesh());
  RC_PRE(input.positions.size() > 4);
  const HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(input);
  RefMesh ref = reference::to_openmesh(input);  // is_collapse_ok is not const
  for (Index h = 0; h < mesh.halfedge_slots(); ++h) {
    const auto rh = reference_halfedge(ref, mesh, h);
    RC_ASSERT(rh.is_valid());
    RC_ASSERT(mesh.can_collapse(h) == ref.is_collapse_ok(rh));
    if (h % 2 == 0) RC_ASSERT(mesh.can_flip(HalfEdgeMesh::edge(h)) == ref.is_flip_ok(ref.edge_handle(rh)));
  }
}

RC_GTEST_PROP(HalfEdgeMesh, LegalFlipsAndCollapsesMatchOpenMesh, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(30), verify::closed_mesh());
  HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(input);
  RefMesh ref = reference::to_openmesh(input);
  const int steps = *rc::gen::inRange(1, 40);
  for (int step = 0; step < steps; ++step) {
    const Index h = *rc::gen::inRange<Index>(0, mesh.halfedge_slots());
    if (!mesh.edge_live(HalfEdgeMesh::edge(h))) continue;
    const auto rh = reference_halfedge(ref, mesh, h);
    const long before = euler(mesh);
    if (*rc::gen::arbitrary<bool>()) {
      if (!mesh.can_flip(HalfEdgeMesh::edge(h))) continue;
      mesh.flip(HalfEdgeMesh::edge(h));
      ref.flip(ref.edge_handle(rh));
    } else {
      if (!mesh.can_collapse(h)) continue;
      mesh.collapse(h);
      ref.collapse(rh);
    }
    RC_ASSERT(mesh.validate() == "");
    RC_ASSERT(euler(mesh) == before);
    RC_ASSERT(verify::first_difference(mesh.to_soup(), reference::to_soup(ref)) == "");
  }
}

RC_GTEST_PROP(HalfEdgeMesh, VertexSplitMovesTheFan, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(30), verify::closed_mesh());
  HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(input);
  const Index p = *rc::gen::inRange<Index>(0, mesh.vertex_slots());
  const Index ring = mesh.valence(p);
  RC_PRE(ring >= 3);
  const Index m = *rc::gen::inRange<Index>(2, ring);
  const Index first = mesh.out(p);
  Index last = first;
  std::vector<Index> arc{mesh.tip(first)};
  for (Index j = 0; j < m; ++j) {
    last = mesh.rotate(last);
    arc.push_back(mesh.tip(last));
  }
  RC_ASSERT(mesh.can_split_vertex(first, last));
  std::vector<Index> before;
  for (const Index a : arc) before.push_back(mesh.valence(a));
  const long chi = euler(mesh);
  const Index u = mesh.split_vertex(first, last);
  RC_ASSERT(mesh.validate() == "");
  RC_ASSERT(euler(mesh) == chi);
  RC_ASSERT(mesh.valence(u) == m + 2);
  RC_ASSERT(mesh.valence(p) == ring - m + 2);
  RC_ASSERT(mesh.position(u) == mesh.position(p));
  for (Index j = 0; j <= m; ++j) RC_ASSERT(mesh.valence(arc[j]) == before[j] + (j == 0 || j == m ? 1U : 0U));
  for (Index j = 1; j < m; ++j) RC_ASSERT(mesh.find_halfedge(p, arc[j]) == kInvalid);
}

RC_GTEST_PROP(HalfEdgeMesh, IllegalSplitsAreRefused, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(20), verify::closed_mesh());
  const HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(input);
  const Index p = *rc::gen::inRange<Index>(0, mesh.vertex_slots());
  const Index first = mesh.out(p);
  RC_ASSERT(!mesh.can_split_vertex(first, first));
  RC_ASSERT(!mesh.can_split_vertex(first, mesh.rotate(first)));  // one face only: p would be unchanged
  RC_ASSERT(!mesh.can_split_vertex(first, HalfEdgeMesh::twin(first)));  // not both leaving p
}

// Replacing the star of v by the same star with sector 0 split at a new vertex u:
//
//      x1 ------ x0            x1 ------ x0
//        \      /               \  u   /
//         \    /       ->         \/ \ /
//          \  /                    \ /
//           v                       v
//
// is legal and raises v, x0, x1 by one; the same triangles reversed, or with a live vertex as u, are not.
RC_GTEST_PROP(HalfEdgeMesh, StarReplacementSplitsASector, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(30), verify::closed_mesh());
  HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(input);
  const Index v = *rc::gen::inRange<Index>(0, mesh.vertex_slots());
  const Index start = mesh.out(v);
  std::vector<Index> link;
  for (Index g = start; link.empty() || g != start; g = mesh.rotate(g)) link.push_back(mesh.tip(g));
  const Index x0 = link[0], x1 = link[1];
  const Index other = *rc::gen::inRange<Index>(0, mesh.vertex_slots());
  const Index u = mesh.add_vertex((1.0 / 3.0) * (mesh.position(v) + mesh.position(x0) + mesh.position(x1)));
  std::vector<Triangle> triangles{{v, x0, u}, {x0, x1, u}, {x1, v, u}};
  for (std::size_t i = 1; i < link.size(); ++i) triangles.push_back({v, link[i], link[(i + 1) % link.size()]});
  std::vector<Triangle> reversed;
  for (const Triangle& t : triangles) reversed.push_back({t[0], t[2], t[1]});
  RC_ASSERT(!mesh.can_replace_star(start, reversed));
  std::vector<Triangle> with_live = triangles;
  for (Triangle& t : with_live) {
    for (VertexIndex& c : t) c = c == u ? other : c;
  }
  RC_ASSERT(!mesh.can_replace_star(start, with_live));
  RC_ASSERT(mesh.can_replace_star(start, triangles));
  const Index dv = mesh.valence(v), d0 = mesh.valence(x0), d1 = mesh.valence(x1);
  const long chi = euler(mesh) - 1;  // u is counted but not yet connected
  mesh.replace_star(start, triangles);
  RC_ASSERT(mesh.validate() == "");
  RC_ASSERT(euler(mesh) == chi);
  RC_ASSERT(mesh.valence(u) == 3U);
  RC_ASSERT(mesh.valence(v) == dv + 1);
  RC_ASSERT(mesh.valence(x0) == d0 + 1);
  RC_ASSERT(mesh.valence(x1) == d1 + 1);
}

RC_GTEST_PROP(HalfEdgeMesh, CompactKeepsTheSoup, ()) {
  const TriangleSoup input = *rc::gen::resize(verify::property_size(30), verify::closed_mesh());
  HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(input);
  for (Index h = 0; h < mesh.halfedge_slots(); h += 7) {
    if (mesh.edge_live(HalfEdgeMesh::edge(h)) && mesh.can_collapse(h)) mesh.collapse(h);
  }
  const TriangleSoup before = mesh.to_soup();
  const Index slots = mesh.vertex_slots();
  std::vector<bool> live;
  for (Index v = 0; v < slots; ++v) live.push_back(mesh.vertex_live(v));
  const Compaction map = mesh.compact();
  RC_ASSERT(mesh.validate() == "");
  RC_ASSERT(mesh.vertex_slots() == mesh.live_vertices());
  RC_ASSERT(mesh.face_slots() == mesh.live_faces());
  RC_ASSERT(mesh.edge_slots() == mesh.live_edges());
  RC_ASSERT(verify::first_difference(mesh.to_soup(), before) == "");
  Index expected = 0;
  for (Index v = 0; v < slots; ++v) RC_ASSERT(map.vertices[v] == (live[v] ? expected++ : kInvalid));
}

// The tetrahedron, seen from above vertex 0 (1, 2, 3 the base):
//
//      1-------3
//       `.   .'
//         `0'
//          |
//          2
//
// every edge has a valence-3 opposite vertex, so no collapse or flip keeps it simplicial.
TEST(HalfEdgeMesh, TetrahedronAllowsNothing) {
  const HalfEdgeMesh mesh = HalfEdgeMesh::from_soup(verify::tetrahedron());
  for (Index h = 0; h < mesh.halfedge_slots(); ++h) {
    EXPECT_FALSE(mesh.can_collapse(h));
    EXPECT_FALSE(mesh.can_flip(HalfEdgeMesh::edge(h)));
  }
}

TEST(HalfEdgeMesh, FromSoupRejectsWhatIsNotAClosedManifold) {
  TriangleSoup open = verify::octahedron();
  open.triangles.pop_back();
  EXPECT_THROW(HalfEdgeMesh::from_soup(open), std::invalid_argument);
  TriangleSoup flipped = verify::octahedron();
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);  // an edge used twice in one direction
  EXPECT_THROW(HalfEdgeMesh::from_soup(flipped), std::invalid_argument);
  TriangleSoup isolated = verify::octahedron();
  isolated.positions.push_back({5, 5, 5});
  EXPECT_THROW(HalfEdgeMesh::from_soup(isolated), std::invalid_argument);
  TriangleSoup two = verify::disjoint_union(verify::octahedron(), verify::octahedron(), {0, 0, 0});
  for (Triangle& t : two.triangles) {
    for (VertexIndex& v : t) v = v == 6 ? 0 : v;  // glue the second copy's vertex 0 to the first's: a bow tie
  }
  two.positions.erase(two.positions.begin() + 6);
  for (Triangle& t : two.triangles) {
    for (VertexIndex& v : t) v = v > 6 ? v - 1 : v;
  }
  EXPECT_THROW(HalfEdgeMesh::from_soup(two), std::invalid_argument);
}

TEST(HalfEdgeMesh, ValidateReportsBrokenReferences) {
  const TriangleSoup input = verify::octahedron();
  const HalfEdgeMesh good = HalfEdgeMesh::from_soup(input);
  ASSERT_EQ(good.validate(), "");
  // Rebuild the octahedron's arrays and break one reference at a time.
  IndexArray next, vertex, face, vh, fh;
  for (Index h = 0; h < good.halfedge_slots(); ++h) {
    next.push_back(good.next(h));
    vertex.push_back(good.tip(h));
    face.push_back(good.face(h));
  }
  for (Index v = 0; v < good.vertex_slots(); ++v) vh.push_back(good.out(v));
  for (Index f = 0; f < good.face_slots(); ++f) fh.push_back(good.face_halfedge(f));
  const auto broken = [&](auto edit) {
    auto n = next, ve = vertex, fa = face, v = vh, f = fh;
    edit(n, ve, fa, v, f);
#ifndef MESH567_CHECKS
    return HalfEdgeMesh::assemble(good.positions(), n, ve, fa, v, f).validate();
#else
    try {
      return HalfEdgeMesh::assemble(good.positions(), n, ve, fa, v, f).validate();
    } catch (const std::logic_error& e) {
      return std::string(e.what());
    }
#endif
  };
  using V = IndexArray;
  EXPECT_NE(broken([](V& n, V&, V&, V&, V&) { std::swap(n[0], n[1]); }), "");
  EXPECT_NE(broken([](V&, V& ve, V&, V&, V&) { ve[0] = ve[1]; }), "");
  EXPECT_NE(broken([](V&, V&, V& fa, V&, V&) { fa[0] = fa[0] == 0 ? 1 : 0; }), "");
  EXPECT_NE(broken([](V&, V&, V&, V& v, V&) { v[0] = v[0] ^ 1U; }), "");
  EXPECT_NE(broken([](V&, V&, V&, V&, V& f) { f[0] = kInvalid; }), "");
}

}  // namespace
}  // namespace mesh567::optimized
