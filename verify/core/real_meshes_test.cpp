// The real closed meshes of ../shared/meshes/README.md, read as indexed (no welding), must validate and
// have the sizes, genus, irregular-vertex shares (to the table's printed precision) and maximum valence
// that the table lists.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <string>

#include "core/io/read_mesh.hpp"
#include "core/mesh_stats.hpp"

namespace mesh567 {
namespace {

struct TableRow {
  const char* folder;  // MESH567_REAL_MESH_DIR for "cgal", MESH567_SHARED_MESH_DIR/thesis for "thesis"
  const char* file;
  std::size_t vertices;
  std::size_t faces;
  long genus;
  double low_percent;   // valence 3 or 4, as printed
  double high_percent;  // valence above 7, as printed
  int max_valence;

  friend std::ostream& operator<<(std::ostream& os, const TableRow& row) { return os << row.folder << "/" << row.file; }
};

// Copied from the README's tables, except two "low" cells that no vertex count can produce: fandisk's
// 0.78% (50.2 to 50.8 of 6475 vertices) and cow's 10.29% (298.7 to 298.97 of 2904). Three independent
// counts (compute_stats, the brute-force counter and OpenMesh's valence) find 50 and 299 vertices of
// valence 3 or 4, which print as 0.77% and 10.30%.
constexpr TableRow kTable[] = {
    {"cgal", "u.off", 86, 168, 0, 13.95, 12.79, 14},
    {"cgal", "mpi_triang.off", 90, 180, 1, 32.22, 22.22, 11},
    {"cgal", "joint.off", 221, 446, 2, 1.36, 8.6, 19},
    {"cgal", "eight.off", 315, 634, 2, 1.27, 3.17, 9},
    {"cgal", "helmet.off", 496, 1000, 3, 7.66, 9.48, 10},
    {"cgal", "anchor.off", 519, 1050, 4, 3.28, 7.71, 34},
    {"cgal", "elephant.off", 2775, 5558, 3, 2.63, 3.6, 9},
    {"cgal", "knot1.off", 3200, 6400, 1, 0, 0, 7},
    {"cgal", "fandisk.off", 6475, 12946, 0, 0.77, 0.8, 9},
    {"cgal", "turbine.off", 9210, 18460, 11, 0.26, 2.18, 16},
    {"cgal", "armadillo.off", 26002, 52000, 0, 5.54, 6.64, 11},
    {"cgal", "bunny00.off", 37706, 75408, 0, 2.86, 3.56, 10},
    {"thesis", "venus.off", 711, 1418, 0, 9.28, 10.41, 10},
    {"thesis", "eight.off", 766, 1536, 2, 0, 0.52, 8},
    {"thesis", "cow.off", 2904, 5804, 0, 10.30, 2.65, 10},
    {"thesis", "horse.off", 19851, 39698, 0, 6.67, 9.53, 14},
    {"thesis", "fish.off", 24980, 49956, 0, 8.45, 9.77, 11},
};

std::filesystem::path folder_of(const TableRow& row) {
  if (std::string(row.folder) == "cgal") return MESH567_REAL_MESH_DIR;
  const std::string shared = MESH567_SHARED_MESH_DIR;
  return shared.empty() ? std::filesystem::path{} : std::filesystem::path(shared) / "thesis";
}

double percent_of(const MeshStats& stats, bool (*counts)(int valence)) {
  std::size_t n = 0;
  for (const auto& [d, k] : stats.valence) {
    if (counts(d)) n += k;
  }
  return 100.0 * static_cast<double>(n) / static_cast<double>(stats.vertices);
}

class RealMesh : public testing::TestWithParam<TableRow> {};

TEST_P(RealMesh, MatchesTheTable) {
  const TableRow& row = GetParam();
  const std::filesystem::path folder = folder_of(row);
  if (folder.empty()) GTEST_SKIP() << "no folder configured for " << row.folder << " meshes (see verify/CMakeLists.txt)";
  const std::filesystem::path path = folder / row.file;
  if (!std::filesystem::is_regular_file(path)) GTEST_SKIP() << path << " is absent (run .ci/install-deps)";

  const MeshStats stats = compute_stats(read_mesh(path).soup);
  EXPECT_TRUE(stats.valid) << (stats.problems.empty() ? "" : stats.problems.front());
  EXPECT_EQ(stats.vertices, row.vertices);
  EXPECT_EQ(stats.faces, row.faces);
  EXPECT_EQ(stats.genus, row.genus);
  EXPECT_EQ(stats.max_valence, row.max_valence);
  // The table prints at most two decimals.
  EXPECT_NEAR(percent_of(stats, [](int d) { return d == 3 || d == 4; }), row.low_percent, 0.005 + 1e-9);
  EXPECT_NEAR(percent_of(stats, [](int d) { return d > 7; }), row.high_percent, 0.005 + 1e-9);
  EXPECT_EQ(3 * stats.faces, 2 * stats.edges);
}

INSTANTIATE_TEST_SUITE_P(Table, RealMesh, testing::ValuesIn(kTable), [](const testing::TestParamInfo<TableRow>& param_info) {
  std::string name = std::string(param_info.param.folder) + "_" + param_info.param.file;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
});

}  // namespace
}  // namespace mesh567
