// validate() must accept every valid closed manifold and name the offending element of every defect
// class. Defects are made by mutating valid generated meshes, so each property knows the exact element
// the report has to name.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/validate.hpp"
#include "verify/support/closed_mesh_generators.hpp"

namespace mesh567::verify {
namespace {

std::string face_text(const TriangleSoup& soup, std::size_t f) {
  const Triangle& t = soup.triangles[f];
  return "face " + std::to_string(f) + " (" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
         std::to_string(t[2]) + ")";
}

std::string edge_text(VertexIndex a, VertexIndex b) {
  return "edge (" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) + ")";
}

//! Whether one problem contains every one of the fragments.
bool reports(const ValidationReport& report, std::initializer_list<std::string> fragments) {
  return std::any_of(report.problems.begin(), report.problems.end(), [&](const std::string& problem) {
    return std::all_of(fragments.begin(), fragments.end(),
                       [&](const std::string& f) { return problem.find(f) != std::string::npos; });
  });
}

std::size_t any_face(const TriangleSoup& soup) { return *rc::gen::inRange<std::size_t>(0, soup.triangles.size()); }

RC_GTEST_PROP(Validate, ValidMeshesHaveNoProblemsAndNoNotes, ()) {
  const ValidationReport report = validate(*any_mesh());
  RC_ASSERT(report.valid);
  RC_ASSERT(report.problems.empty());
  RC_ASSERT(report.notes.empty());
}

RC_GTEST_PROP(Validate, DeletingAFaceLeavesTheSmallestOfItsEdgesOnTheBoundary, ()) {
  TriangleSoup soup = *any_mesh();
  const std::size_t f = any_face(soup);
  const Triangle t = soup.triangles[f];
  soup.triangles.erase(soup.triangles.begin() + static_cast<std::ptrdiff_t>(f));
  const ValidationReport report = validate(soup);
  RC_ASSERT(!report.valid);
  // The three edges of the hole are the only boundary edges; the report names the smallest first.
  std::array<std::pair<VertexIndex, VertexIndex>, 3> edges{};
  for (std::size_t c = 0; c < 3; ++c) edges[c] = std::minmax(t[c], t[(c + 1) % 3]);
  const auto smallest = *std::min_element(edges.begin(), edges.end());
  RC_ASSERT(reports(report, {edge_text(smallest.first, smallest.second) + " is on the boundary", "(and 2 more"}));
  RC_ASSERT(!reports(report, {"--weld"}));
}

RC_GTEST_PROP(Validate, ReversingOneFaceIsAnInconsistentOrientationAtThatFace, ()) {
  TriangleSoup soup = *any_mesh();
  const std::size_t f = any_face(soup);
  std::swap(soup.triangles[f][1], soup.triangles[f][2]);
  const ValidationReport report = validate(soup);
  RC_ASSERT(!report.valid);
  RC_ASSERT(reports(report, {"same direction", face_text(soup, f), "inconsistent"}));
}

RC_GTEST_PROP(Validate, ACopiedFaceIsADuplicateFace, ()) {
  TriangleSoup soup = *any_mesh();
  const std::size_t f = any_face(soup);
  const auto r = *rc::gen::inRange<std::size_t>(0, 3);
  const Triangle& t = soup.triangles[f];
  soup.triangles.push_back({t[r], t[(r + 1) % 3], t[(r + 2) % 3]});
  const ValidationReport report = validate(soup);
  RC_ASSERT(reports(report, {face_text(soup, f) + " and face " + std::to_string(soup.triangles.size() - 1) +
                             " are the same face"}));
  RC_ASSERT(reports(report, {"is shared by 3 faces"}));
}

RC_GTEST_PROP(Validate, AReversedCopyIsTwoFacesOnTheSameVertices, ()) {
  TriangleSoup soup = *any_mesh();
  const std::size_t f = any_face(soup);
  const Triangle t = soup.triangles[f];
  soup.triangles.push_back({t[0], t[2], t[1]});
  const ValidationReport report = validate(soup);
  RC_ASSERT(reports(report, {face_text(soup, f), face_text(soup, soup.triangles.size() - 1), "opposite orientations"}));
}

RC_GTEST_PROP(Validate, AThirdFaceOnAnEdgeIsReportedWithAllThreeFaces, ()) {
  TriangleSoup soup = *any_mesh();
  const std::size_t f = any_face(soup);
  const Triangle t = soup.triangles[f];
  // A fin: a new vertex far outside, on a new face through edge t[0]-t[1].
  soup.positions.push_back(soup.positions[t[0]] + Vec3{1e3, 2e3, 3e3});
  soup.triangles.push_back({t[0], t[1], static_cast<VertexIndex>(soup.positions.size() - 1)});
  const ValidationReport report = validate(soup);
  RC_ASSERT(reports(report, {edge_text(t[0], t[1]) + " is shared by 3 faces", std::to_string(f),
                             std::to_string(soup.triangles.size() - 1)}));
}

RC_GTEST_PROP(Validate, GluingTwoMeshesAtAVertexMakesABowTie, ()) {
  const TriangleSoup a = *any_mesh();
  const TriangleSoup b = *any_mesh();
  TriangleSoup soup = disjoint_union(a, b, {1e3, 0, 0});
  const auto va = *rc::gen::inRange<VertexIndex>(0, static_cast<VertexIndex>(a.positions.size()));
  const auto vb = *rc::gen::inRange<VertexIndex>(static_cast<VertexIndex>(a.positions.size()),
                                                 static_cast<VertexIndex>(soup.positions.size()));
  for (Triangle& t : soup.triangles) std::replace(t.begin(), t.end(), vb, va);
  RC_ASSERT(drop_unreferenced_vertices(soup) == 1u);
  const ValidationReport report = validate(soup);
  RC_ASSERT(report.problems ==
            std::vector<std::string>{"vertex " + std::to_string(va) + " is non-manifold: its faces form 2 separate fans (a bow-tie)"});
}

RC_GTEST_PROP(Validate, ANonFiniteCoordinateNamesTheVertex, ()) {
  TriangleSoup soup = *any_mesh();
  const auto v = *rc::gen::inRange<std::size_t>(0, soup.positions.size());
  const double bad = *rc::gen::element(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                                       -std::numeric_limits<double>::infinity());
  soup.positions[v].y = bad;
  const ValidationReport report = validate(soup);
  RC_ASSERT(reports(report, {"vertex " + std::to_string(v) + " has a non-finite coordinate"}));
}

RC_GTEST_PROP(Validate, AnIndexOutOfRangeNamesTheFaceAndTheIndex, ()) {
  TriangleSoup soup = *any_mesh();
  const std::size_t f = any_face(soup);
  const auto corner = *rc::gen::inRange<std::size_t>(0, 3);
  const auto bad = static_cast<VertexIndex>(soup.positions.size() + *rc::gen::inRange<std::size_t>(0, 1000));
  soup.triangles[f][corner] = bad;
  const ValidationReport report = validate(soup);
  RC_ASSERT(reports(report, {face_text(soup, f) + " has vertex index " + std::to_string(bad) + " out of range"}));
}

RC_GTEST_PROP(Validate, ARepeatedVertexNamesTheFace, ()) {
  TriangleSoup soup = *any_mesh();
  const std::size_t f = any_face(soup);
  soup.triangles[f][2] = soup.triangles[f][0];
  const ValidationReport report = validate(soup);
  RC_ASSERT(reports(report, {face_text(soup, f) + " repeats vertex " + std::to_string(soup.triangles[f][0])}));
}

RC_GTEST_PROP(Validate, MovingAVertexOntoANeighbourGivesZeroAreaFaces, ()) {
  TriangleSoup soup = *any_mesh();
  const std::size_t f = any_face(soup);
  const Triangle t = soup.triangles[f];
  soup.positions[t[2]] = soup.positions[t[0]];
  const ValidationReport report = validate(soup);
  RC_ASSERT(!report.valid);
  // Only faces around the moved vertex can degenerate; the two on edge t[0]-t[2] certainly do.
  std::size_t first = soup.triangles.size();
  std::size_t degenerate = 0;
  for (std::size_t g = 0; g < soup.triangles.size(); ++g) {
    const Triangle& u = soup.triangles[g];
    if (std::find(u.begin(), u.end(), t[2]) == u.end()) continue;
    const Vec3& p = soup.positions[u[0]];
    if (cross(soup.positions[u[1]] - p, soup.positions[u[2]] - p) == Vec3{}) {
      first = std::min(first, g);
      ++degenerate;
    }
  }
  RC_ASSERT(degenerate >= 2u);
  RC_ASSERT(reports(report, {face_text(soup, first) + " has zero area", "(and " + std::to_string(degenerate - 1) + " more"}));
}

RC_GTEST_PROP(Validate, AnUnweldedFaceNotesTheCoincidentVertices, ()) {
  TriangleSoup soup = *any_mesh();
  const std::size_t f = any_face(soup);
  // Give face f its own copies of its three vertices: the surface is unchanged but no longer connected.
  for (VertexIndex& v : soup.triangles[f]) {
    soup.positions.push_back(soup.positions[v]);
    v = static_cast<VertexIndex>(soup.positions.size() - 1);
  }
  const ValidationReport report = validate(soup);
  // The library names the coincident pair; the advice naming a command-line option is the CLI's.
  RC_ASSERT(reports(report, {"is on the boundary", "the same position", "may just be unwelded"}));
  RC_ASSERT(!reports(report, {"--weld"}));
  const auto boundary = std::find_if(report.details.begin(), report.details.end(),
                                     [](const Problem& p) { return p.kind == ProblemKind::boundary_edge; });
  RC_ASSERT(boundary != report.details.end());
  RC_ASSERT(boundary->coincident.has_value());
  const auto [low, high] = *boundary->coincident;
  RC_ASSERT(low < high);
  RC_ASSERT(soup.positions[low] == soup.positions[high]);
}

RC_GTEST_PROP(Validate, ProblemsComeInTheOrderOfTheirFixes, ()) {
  // Unwelded (open, with coincident positions), and flat: the boundary is reported first, because
  // repair needs a closed mesh; the details' kinds never go backwards in ProblemKind's order.
  TriangleSoup soup = *closed_mesh();
  const std::size_t f = any_face(soup);
  const Triangle t = soup.triangles[f];
  soup.positions[t[1]] = soup.positions[t[0]];  // faces on edge t0-t1 now have zero area
  for (VertexIndex& v : soup.triangles[f]) {
    soup.positions.push_back(soup.positions[v]);
    v = static_cast<VertexIndex>(soup.positions.size() - 1);
  }
  const ValidationReport report = validate_input(soup);
  RC_ASSERT(report.details.size() >= 2u);
  RC_ASSERT(report.details.front().kind == ProblemKind::boundary_edge);
  RC_ASSERT(report.details.front().coincident.has_value());
  RC_ASSERT(std::any_of(report.details.begin(), report.details.end(),
                        [](const Problem& p) { return p.kind == ProblemKind::zero_area; }));
  for (std::size_t i = 1; i < report.details.size(); ++i) {
    RC_ASSERT(report.details[i - 1].kind < report.details[i].kind);
  }
  RC_ASSERT(report.problems.size() == report.details.size());
  for (std::size_t i = 0; i < report.details.size(); ++i) RC_ASSERT(report.problems[i] == report.details[i].message);
}

RC_GTEST_PROP(Validate, UnreferencedVerticesAreANoteNotAProblem, ()) {
  TriangleSoup soup = *any_mesh();
  const TriangleSoup original = soup;
  const auto extra = *rc::gen::inRange<std::size_t>(1, 5);
  const auto at = *rc::gen::inRange<std::size_t>(0, soup.positions.size() + 1);
  // Insert the unused vertices at position `at`, shifting the indices after it.
  soup.positions.insert(soup.positions.begin() + static_cast<std::ptrdiff_t>(at), extra, Vec3{7, 7, 7});
  for (Triangle& t : soup.triangles) {
    for (VertexIndex& v : t) {
      if (v >= at) v += static_cast<VertexIndex>(extra);
    }
  }
  const ValidationReport report = validate(soup);
  RC_ASSERT(report.valid);
  RC_ASSERT(report.notes.size() == 1u);
  RC_ASSERT(report.notes[0] == std::to_string(extra) + " vertices are referenced by no face (the first is vertex " +
                                   std::to_string(at) + ")");
  RC_ASSERT(drop_unreferenced_vertices(soup) == extra);
  RC_ASSERT(soup == original);
}

TEST(Validate, EmptyMeshIsAProblem) {
  EXPECT_EQ(validate(TriangleSoup{}).problems, std::vector<std::string>{"empty mesh: no faces"});
  TriangleSoup only_vertices;
  only_vertices.positions = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(validate(only_vertices).valid);
}

TEST(Validate, TwoFacesBackToBackAreNotAClosedManifold) {
  //   2
  //   |\      face 0 (0, 1, 2) seen from +z, face 1 (0, 2, 1) from -z: every edge has two faces in
  //   | \     opposite directions, yet the "pillow" is not simplicial.
  //   0--1
  TriangleSoup pillow;
  pillow.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  pillow.triangles = {{0, 1, 2}, {0, 2, 1}};
  const ValidationReport report = validate(pillow);
  EXPECT_EQ(report.problems, std::vector<std::string>{
                                 "face 0 (0, 1, 2) and face 1 (0, 2, 1) lie on the same three vertices with opposite orientations"});
}

TEST(Validate, CollinearCornersAreZeroArea) {
  // A closed tetrahedron whose vertex 3 sits on edge 0-1, so face 1 (0, 1, 3) is flat:
  //   2
  //   | `.
  //   |   `.
  //   0--3--1
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {1, 0, 0}};
  soup.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  EXPECT_EQ(validate(soup).problems, std::vector<std::string>{"face 1 (0, 1, 3) has zero area"});
}

TEST(Validate, InputFacesTooThinToSubdivideAreRejected) {
  // Vertex 3 is 1e-16 above vertex 0: faces 1 and 3 are a hair's breadth from flat, so 1-to-9
  // subdivision would round some of their pieces to exactly zero area. A mesh 1e9 times larger with the
  // same shape is just as thin; one with a 1e-9 height is not.
  for (const double size : {1.0, 1e9}) {
    TriangleSoup soup;
    soup.positions = {{0, 0, 0}, {size, 0, 0}, {0, size, 0}, {0, 0, 1e-16 * size}};
    soup.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    EXPECT_TRUE(validate(soup).valid);  // a mesh, but not one the pipelines can refine
    const ValidationReport report = validate_input(soup);
    ASSERT_FALSE(report.valid);
    EXPECT_NE(report.problems.front().find("face 1 (0, 1, 3) is degenerate: its height"), std::string::npos)
        << report.problems.front();
    EXPECT_NE(report.problems.front().find("(and 1 more like it)"), std::string::npos) << report.problems.front();
    soup.positions[3].z = 1e-9 * size;
    EXPECT_TRUE(validate_input(soup).valid) << validate_input(soup).problems.front();
  }
}

TEST(Validate, DropUnreferencedVerticesKeepsColoursAndOrder) {
  TriangleSoup soup;
  soup.positions = {{9, 9, 9}, {0, 0, 0}, {1, 0, 0}, {8, 8, 8}, {0, 1, 0}};
  soup.colors = {{9, 9, 9}, {0, 0, 0}, {1, 0, 0}, {8, 8, 8}, {0, 1, 0}};
  soup.triangles = {{1, 2, 4}};
  EXPECT_EQ(drop_unreferenced_vertices(soup), 2u);
  EXPECT_EQ(soup.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(soup.colors, (std::vector<Rgb>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  EXPECT_EQ(soup.triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST(Validate, DropUnreferencedVerticesRefusesOutOfRangeIndices) {
  TriangleSoup soup = tetrahedron();
  soup.triangles[2][1] = 4;
  const TriangleSoup before = soup;
  EXPECT_THROW(drop_unreferenced_vertices(soup), std::out_of_range);
  EXPECT_EQ(soup, before);
}

// Scale, not speed (speed is the benchmarks' business): validation of a million-face mesh completes and
// accepts it, which an algorithm quadratic in the face count would not do within the test's timeout.
TEST(Validate, AMillionFaceMeshIsValid) {
  const TriangleSoup soup = ellipsoid(360);  // 1,036,800 faces
  const ValidationReport report = validate(soup);
  EXPECT_TRUE(report.valid);
  EXPECT_TRUE(report.problems.empty());
}

}  // namespace
}  // namespace mesh567::verify
