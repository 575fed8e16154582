// load_input: the one input contract of every front end. It drops unreferenced vertices, repairs only when
// asked and only a mesh whose sole problems are degenerate faces, and reports an invalid mesh by the first
// problem in the order of the fixes, as a kind the caller can advise on.
#include <gtest/gtest.h>

#include <string>

#include "core/input/invalid_mesh_error.hpp"
#include "core/input/load_input.hpp"

namespace mesh567 {
namespace {

// The octahedron with vertex 4 at the midpoint of vertices 0 and 2 (face 0 (0, 2, 4) is flat) and an
// unused vertex 6 at the end.
const std::string kCapOctahedron =
    "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0.5 0.5 0\nv 0 0 -1\nv 9 9 9\n"
    "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";

TEST(LoadInput, ReportsAFlatFaceAsARepairableKindNamingTheFile) {
  try {
    load_input_from_bytes(kCapOctahedron, MeshFormat::obj, "cap.obj");
    FAIL() << "a flat face is not what the pipelines accept";
  } catch (const InvalidMeshError& error) {
    EXPECT_EQ(error.problem().kind, ProblemKind::zero_area);
    EXPECT_TRUE(repairable(error.problem().kind));
    EXPECT_EQ(std::string(error.what()), "cap.obj: face 0 (0, 2, 4) has zero area");
    EXPECT_EQ(error.where().file, "cap.obj");
  }
}

TEST(LoadInput, RepairsWhenAskedAndSaysWhatItDid) {
  LoadOptions options;
  options.repair = true;
  const LoadedInput input = load_input_from_bytes(kCapOctahedron, MeshFormat::obj, "cap.obj", options);
  EXPECT_EQ(input.unreferenced_dropped, 1u);
  ASSERT_TRUE(input.repair.has_value());
  EXPECT_EQ(input.repair->flips, 1u);
  EXPECT_EQ(input.repair->collapses, 0u);
  EXPECT_TRUE(input.validation.valid);
  EXPECT_EQ(input.soup.positions.size(), 6u);
  EXPECT_EQ(input.soup.triangles.size(), 8u);
}

TEST(LoadInput, WithoutRequiringValidityReturnsTheProblemsInsteadOfThrowing) {
  LoadOptions options;
  options.require_valid = false;
  const LoadedInput input = load_input_from_bytes(kCapOctahedron, MeshFormat::obj, "cap.obj", options);
  EXPECT_FALSE(input.validation.valid);
  ASSERT_EQ(input.validation.details.size(), 1u);
  EXPECT_EQ(input.validation.details.front().kind, ProblemKind::zero_area);
  EXPECT_FALSE(input.repair.has_value());
}

TEST(LoadInput, DoesNotRepairAnOpenMeshAndReportsItsBoundaryFirst) {
  // Without its last face the cap octahedron is open: repair needs a closed mesh, so it does not run and
  // the boundary comes before the flat face.
  const std::string open = kCapOctahedron.substr(0, kCapOctahedron.rfind("f "));
  LoadOptions options;
  options.repair = true;
  options.require_valid = false;
  const LoadedInput input = load_input_from_bytes(open, MeshFormat::obj, "open.obj", options);
  EXPECT_FALSE(input.repair.has_value());
  ASSERT_EQ(input.validation.details.size(), 2u);
  EXPECT_EQ(input.validation.details[0].kind, ProblemKind::boundary_edge);
  EXPECT_FALSE(input.validation.details[0].coincident.has_value());
  EXPECT_EQ(input.validation.details[1].kind, ProblemKind::zero_area);
  options.require_valid = true;
  try {
    load_input_from_bytes(open, MeshFormat::obj, "open.obj", options);
    FAIL() << "an open mesh is not what the pipelines accept";
  } catch (const InvalidMeshError& error) {
    EXPECT_EQ(error.problem().kind, ProblemKind::boundary_edge);
  }
}

TEST(LoadInput, ReadErrorsStayReadErrors) {
  EXPECT_THROW(load_input_from_bytes("v 0 0 0\nf 1 2 3\n", MeshFormat::obj, "bad.obj"), InputError);
  EXPECT_THROW(load_input("/nonexistent/mesh.obj"), InputError);
}

}  // namespace
}  // namespace mesh567
