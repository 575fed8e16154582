// The robustness contract of the mesh567 tool, run against the real binary: every bad input in
// verify/data/bad_inputs/ (and a few built here because they cannot be committed: a 100 MB line, a
// directory, paths that cannot be opened) is rejected with exit code 1 and a message naming the file and
// the line, byte or mesh element at fault; no failed run leaves an output or temporary file behind; and an
// output that cannot be written leaves the destination's old contents as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

const fs::path kCatalogue = fs::path(MESH567_SOURCE_DIR) / "verify" / "data" / "bad_inputs";
const std::string kSample = std::string(MESH567_SOURCE_DIR) + "/app/sample/eight.off";

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

//! A fresh folder per test. Commands' stdout and stderr are captured beside work(), not in it, so that a
//! test can demand work() holds exactly what it put there: any leftover is a leaked output or temporary.
class Scratch {
 public:
  Scratch() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(test->test_suite_name()) + "_" + test->name();
    std::replace_if(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) == 0; }, '_');
    root_ = fs::temp_directory_path() / ("mesh567_bad_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(root_);
    fs::create_directories(work());
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  fs::path work() const { return root_ / "work"; }

  //! Runs `mesh567 arguments` through /bin/sh; `shell_prefix` runs first in the same shell (trap, ulimit).
  CommandResult run(const std::string& arguments, const std::string& shell_prefix = "") const {
    const fs::path out = root_ / "stdout.txt";
    const fs::path err = root_ / "stderr.txt";
    const std::string command = shell_prefix + std::string(MESH567_CLI) + " " + arguments + " >" + out.string() +
                                " 2>" + err.string();
    const int status = std::system(command.c_str());
    CommandResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = slurp(out);
    result.err = slurp(err);
    return result;
  }

  fs::path write(const std::string& name, const std::string& contents) const {
    const fs::path path = work() / name;
    std::ofstream(path, std::ios::binary) << contents;
    return path;
  }

  //! Names in work(), sorted, hidden ones (where temporary files go) included.
  std::vector<std::string> left() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(work())) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path root_;
};

using Names = std::vector<std::string>;

//! The message a bad input must produce: "error: PATH" + where + ": ...", one line, each fragment in it.
void expect_error(const CommandResult& r, const std::string& path, const std::string& where, const Names& fragments) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string prefix = "error: " + path + where + ": ";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << "expected the prefix '" << prefix << "' in:\n" << r.err;
  for (const std::string& fragment : fragments) {
    EXPECT_NE(r.err.find(fragment), std::string::npos) << "expected '" << fragment << "' in:\n" << r.err;
  }
  // A crash, an assert or an exception that escaped the readers would show as more or different lines.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.find("internal"), std::string::npos) << r.err;
}

// ---------------------------------------------------------------------------------------------------------
// The catalogue: one row per committed file.

enum class Defect {
  unreadable,  //!< the readers reject it: stats and remesh both exit 1 with the same message
  invalid,     //!< it reads, but is no closed oriented manifold: stats exits 0 listing it, remesh exits 1
};

struct Row {
  const char* file;
  Defect defect;
  //! What follows the path in the message: ":LINE", ": byte OFFSET", or "" when the message names the mesh
  //! element itself (topology) or the problem concerns the whole file.
  const char* where;
  Names fragments;
  //! Options given to both commands, e.g. a face limit the otherwise good file exceeds.
  const char* options = "";
};

std::ostream& operator<<(std::ostream& out, const Row& row) { return out << row.file; }

constexpr Defect U = Defect::unreadable;
constexpr Defect I = Defect::invalid;

const std::vector<Row> kRows = {
    // --- OBJ ---
    {"obj_empty.obj", U, "", {"the file contains no faces"}},
    {"obj_vertices_only.obj", U, "", {"the file contains no faces"}},
    // OBJ ignores statements it does not know, so text garbage reads as a file without faces; binary garbage
    // is named as such, with the first byte that is not text.
    {"obj_text_garbage.obj", U, "", {"the file contains no faces"}},
    {"obj_binary_garbage.obj", U, ":1", {"not a text OBJ file (byte 0 is 0x89)"}},
    {"obj_truncated_vertex.obj", U, ":3", {"vertex has 2 coordinates", "'v' needs x y z"}},
    {"obj_truncated_face.obj", U, ":7", {"face has 2 vertices", "a face needs at least 3"}},
    {"obj_index_out_of_range.obj", U, ":7", {"face refers to vertex 9 but the file has 4 vertices"}},
    {"obj_index_zero.obj", U, ":5", {"face index 0 is not allowed"}},
    {"obj_index_too_negative.obj", U, ":4", {"relative face index -4 reaches before the first vertex", "3 defined"}},
    {"obj_index_beyond_32bit.obj", U, ":7", {"face index 99999999999 is larger than 32-bit indices allow"}},
    {"obj_bad_index_token.obj", U, ":7", {"expected a vertex index, found 'four'"}},
    {"obj_nan_coordinate.obj", U, ":3", {"expected a finite number for the vertex's x, found 'nan'"}},
    {"obj_inf_coordinate.obj", U, ":4", {"expected a finite number for the vertex's y, found '-inf'"}},
    {"obj_collinear_quad.obj", U, ":6", {"face with 4 vertices cannot be triangulated"}},
    {"obj_open.obj", I, "", {"edge (0, 2) is on the boundary", "face 0 (0, 2, 1)", "not closed"}},
    {"obj_unwelded_soup.obj", I, "", {"is on the boundary", "vertices 0 and 3 have exactly the same position", "--weld"}},
    // Open (unwelded) and flat: the fix that comes first is said first.
    {"obj_unwelded_and_flat.obj", I, "", {"is on the boundary", "the soup may just be unwelded: try --weld"}},
    {"octahedron_8_faces.obj", U, ":14", {"the mesh has more faces than the face limit of 7"}, "--max-faces 7"},
    // --- OFF ---
    {"off_empty.off", U, ":1", {"file ends where the OFF header keyword should be"}},
    {"off_binary_garbage.off", U, ":1", {"not a text OFF file (byte 0 is 0x89)"}},
    {"off_bad_keyword.off", U, ":1", {"expected the keyword OFF", "found 'OFX'"}},
    {"off_negative_count.off", U, ":2", {"non-negative integers", "found '-4'"}},
    {"off_missing_face_count.off", U, ":2", {"found only 1 number"}},
    {"off_truncated_in_vertices.off", U, ":2", {"declares 4 vertices and 4 faces", "only 12 bytes follow"}},
    {"off_truncated_in_faces.off", U, ":9", {"file ends where face 3 of 4 should be"}},
    {"off_wrong_vertex_count.off", U, ":6", {"expected the face's vertex count, found '0.0'"}},
    {"off_wrong_face_count.off", U, ":11", {"file ends where face 4 of 5 should be"}},
    {"off_face_lists_too_few.off", U, ":8", {"face declares 3 vertices but lists 2"}},
    {"off_declares_1e9_vertices.off", U, ":2", {"declares 1000000000 vertices", "only 26 bytes follow"}},
    {"off_declares_1e9_faces.off", U, ":2", {"declares 1000000000 faces, more than the face limit of 50000000"}},
    {"off_index_out_of_range.off", U, ":9", {"face refers to vertex 4 but the file has 4 vertices"}},
    {"off_index_negative.off", U, ":8", {"face refers to vertex -1"}},
    {"off_nan_coordinate.off", U, ":5", {"expected a finite number for the vertex's z, found 'NaN'"}},
    {"off_overflow_coordinate.off", U, ":4", {"expected a finite number for the vertex's x, found '1e999'"}},
    {"off_flipped_face.off", I, "", {"edge (0, 2) is used in the same direction by face 0 (0, 2, 1) and face 2 (0, 2, 3)",
                                     "orientation is inconsistent"}},
    {"off_duplicate_face.off", I, "", {"face 1 (0, 1, 3) and face 4 are the same face"}},
    {"off_two_faces_same_vertices.off", I, "", {"face 0 (0, 1, 2) and face 1 (0, 2, 1) lie on the same three vertices"}},
    {"off_zero_area_face.off", I, "", {"face 1 (0, 1, 3) has zero area: try --repair"}},
    {"off_sliver_face.off", I, "", {"face 1 (0, 1, 3) is degenerate: its height 1e-16 is below 1e-10", "like it): try --repair"}},
    {"off_unrepairable_cap.off", U, "", {"face 1 (0, 1, 3) is degenerate and cannot be repaired", "changing the topology"}, "--repair"},
    {"off_repairable_cap.off", I, "", {"face 0 (0, 2, 4) has zero area: try --repair"}},
    {"off_repairable_needle.off", I, "", {"face 0 (0, 2, 4) is degenerate: its height", "(and 1 more like it): try --repair"}},
    {"off_repeated_vertex_face.off", I, "", {"face 4 (0, 0, 1) repeats vertex 0"}},
    {"off_bow_tie_vertex.off", I, "", {"vertex 0 is non-manifold", "2 separate fans"}},
    {"off_three_faces_on_edge.off", I, "", {"edge (0, 1) is shared by 3 faces (0, 3, 6)"}},
    {"octahedron_8_faces.off", U, ":2", {"declares 8 faces, more than the face limit of 7"}, "--max-faces 7"},
    // --- PLY, header and ascii body ---
    {"ply_empty.ply", U, ":1", {"not a PLY file"}},
    {"ply_binary_garbage.ply", U, ":1", {"not a PLY file"}},
    {"ply_no_magic.ply", U, ":1", {"not a PLY file: the first line must be 'ply'"}},
    // Without end_header the first vertex line is taken for a header line, and named.
    {"ply_no_end_header.ply", U, ":9", {"unknown header line starting with '0.000000'"}},
    {"ply_unknown_format.ply", U, ":2", {"unknown PLY format 'binary'"}},
    {"ply_unknown_property_type.ply", U, ":9", {"unknown property type 'flaot'"}},
    {"ply_missing_z.ply", U, ":3", {"element 'vertex' has no scalar property 'z'"}},
    {"ply_face_without_vertex_indices.ply", U, ":7", {"element 'face' has no list property 'vertex_indices'"}},
    {"ply_declares_1e9_vertices.ply", U, ":3", {"element 'vertex' declares 1000000000 entries", "only 26 bytes follow"}},
    {"ply_ascii_truncated.ply", U, ":16", {"file ends inside element 'face' entry 2 of 4"}},
    {"ply_ascii_nan_coordinate.ply", U, ":12", {"finite number for x of element 'vertex' entry 2 of 4, found 'nan'"}},
    {"ply_ascii_inf_coordinate.ply", U, ":13", {"finite number for z of element 'vertex' entry 3 of 4, found 'inf'"}},
    {"ply_ascii_index_out_of_range.ply", U, ":16", {"face refers to vertex 9 but the file has 4 vertices"}},
    {"ply_ascii_index_negative.ply", U, ":15", {"vertex index -3 in element 'face' entry 1 of 4 is out of range"}},
    {"ply_ascii_list_count_too_big_for_uchar.ply", U, ":16", {"the vertex count of element 'face' entry 2 of 4", "'300'"}},
    {"octahedron_8_faces.ply", U, ":7", {"declares 8 faces, more than the face limit of 7"}, "--max-faces 7"},
    // --- PLY, binary bodies: places are byte offsets, except header-level checks of the declared sizes ---
    {"ply_binle_truncated.ply", U, ":7", {"element 'face' declares 4 entries", "need at least 100 bytes", "only 90"}},
    {"ply_binle_list_count_past_end.ply", U, ": byte 267", {"file ends inside element 'face' entry 1 of 4"}},
    {"ply_binle_nan_coordinate.ply", U, ": byte 193", {"x of element 'vertex' entry 2 of 4 is not a finite number"}},
    {"ply_binle_index_out_of_range.ply", U, ": byte 243", {"face refers to vertex 7 but the file has 4 vertices"}},
    {"ply_binbe_truncated.ply", U, ":7", {"element 'face' declares 4 entries", "need at least 100 bytes", "only 90"}},
    {"ply_binbe_inf_coordinate.ply", U, ": byte 249", {"y of element 'vertex' entry 3 of 4 is not a finite number"}},
    {"ply_binbe_index_negative.ply", U, ": byte 240", {"vertex index -1 in element 'face' entry 1 of 4 is out of range"}},
    {"ply_binbe_holding_little_endian_data.ply", U, ": byte 214", {"face refers to vertex 33554432"}},
    // --- STL ---
    {"stl_empty.stl", U, ": byte 0", {"not an STL file", "shorter than the 84-byte header"}},
    {"stl_too_short.stl", U, ": byte 0", {"not an STL file"}},
    {"stl_ascii_truncated.stl", U, ":12", {"file ends where 'vertex' should be"}},
    {"stl_ascii_garbage_in_solid.stl", U, ":2", {"expected 'facet' or 'endsolid', found 'hello'"}},
    {"stl_ascii_misspelt_keyword.stl", U, ":5", {"expected 'vertex'", "found 'vertx'"}},
    {"stl_ascii_four_vertices.stl", U, ":7", {"expected 'endloop' (a facet has exactly 3 vertices), found 'vertex'"}},
    {"stl_ascii_nan_coordinate.stl", U, ":5", {"expected a finite number for the vertex's y, found 'nan'"}},
    {"stl_ascii_all_degenerate.stl", U, "", {"all 1 faces collapsed when coincident vertices were merged"}},
    {"stl_ascii_open.stl", I, "", {"edge (1, 2) is on the boundary", "not closed"}},
    {"octahedron_8_faces_ascii.stl", U, ":52", {"the mesh has more triangles than the face limit of 7"}, "--max-faces 7"},
    {"stl_binary_truncated.stl", U, ": byte 80", {"declares 4 triangles, which need 284 bytes, but the file has 234"}},
    // A binary header starting with "solid" makes the file look like ASCII STL; since it is not text, the
    // message is the binary reading's: its size does not match its count.
    {"stl_binary_solid_header_truncated.stl", U, ": byte 80", {"declares 4 triangles, which need 284 bytes, but the file has 234"}},
    {"stl_binary_nan_coordinate.stl", U, ": byte 162", {"triangle 1 has a coordinate that is not a finite number"}},
    {"stl_binary_declares_1e9_triangles.stl", U, ": byte 80",
     {"declares 1000000000 triangles, which need 50000000084 bytes, but the file has 84"}},
    {"octahedron_8_faces_binary.stl", U, ": byte 80", {"declares 8 triangles, more than the face limit of 7"}, "--max-faces 7"},
};

class BadInput : public ::testing::TestWithParam<Row> {};

TEST_P(BadInput, IsRejectedByNameAndPlaceAndLeavesNoOutput) {
  const Row& row = GetParam();
  const Scratch scratch;
  const std::string input = (kCatalogue / row.file).string();
  const fs::path output = scratch.work() / "out.obj";
  const std::string options = std::string(row.options) + " ";

  const CommandResult remesh = scratch.run("remesh -q " + options + input + " -o " + output.string());
  expect_error(remesh, input, row.where, row.fragments);
  EXPECT_EQ(scratch.left(), Names{});

  if (row.defect == Defect::unreadable) {
    const CommandResult stats = scratch.run("stats --json " + options + input);
    EXPECT_EQ(stats.err, remesh.err);
    EXPECT_EQ(stats.exit_code, 1);
    EXPECT_EQ(stats.out, "");
    return;
  }
  const CommandResult stats = scratch.run("stats --json " + options + input);
  ASSERT_EQ(stats.exit_code, 0) << stats.err;
  const nlohmann::json json = nlohmann::json::parse(stats.out);
  EXPECT_EQ(json["valid"], false);
  // remesh reports the first problem; stats lists them all in the same order, that one first.
  const auto& problems = json["problems"];
  const std::string first = remesh.err.substr(std::min(remesh.err.size(), ("error: " + input + ": ").size()));
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems.front().get<std::string>() + "\n", first) << "stats said: " << problems.dump();
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(kRows), [](const ::testing::TestParamInfo<Row>& row_info) {
  std::string name = row_info.param.file;
  std::replace_if(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) == 0; }, '_');
  return name;
});

// The catalogue, its README and its table cannot drift apart, and big files stay out of version control.
TEST(BadInputCatalogue, EveryFileHasARowAndAReadmeEntry) {
  std::set<std::string> rows;
  for (const Row& row : kRows) {
    EXPECT_TRUE(rows.insert(row.file).second) << row.file << " has two rows";
    EXPECT_TRUE(fs::is_regular_file(kCatalogue / row.file)) << row.file;
  }
  EXPECT_GE(rows.size(), 40u);
  const std::string readme = slurp(kCatalogue / "README.md");
  for (const auto& entry : fs::directory_iterator(kCatalogue)) {
    const std::string name = entry.path().filename().string();
    if (name == "README.md") continue;
    EXPECT_TRUE(rows.count(name) == 1) << name << " has no row in kRows";
    EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << name << " is not listed in README.md";
    EXPECT_LT(fs::file_size(entry.path()), 4096u) << name << ": generate big inputs at test time instead";
  }
}

// The --max-faces rows would pass vacuously if the octahedra were broken: without the limit they are good.
TEST(BadInputCatalogue, FaceLimitRowsAreGoodMeshesUnderTheLimit) {
  const Scratch scratch;
  for (const Row& row : kRows) {
    if (std::string(row.options).find("--max-faces") == std::string::npos) continue;
    const CommandResult r = scratch.run("stats --json --max-faces 8 " + (kCatalogue / row.file).string());
    ASSERT_EQ(r.exit_code, 0) << row.file << ": " << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["valid"], true) << row.file;
  }
}

// Lines are numbered from 1, so even the end of an empty file is on line 1, never line 0.
TEST(BadInputCatalogue, EmptyOffIsNotReportedAtLineZero) {
  const Scratch scratch;
  const std::string input = (kCatalogue / "off_empty.off").string();
  const CommandResult r = scratch.run("stats " + input);
  EXPECT_EQ(r.err.find(input + ":0:"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind("error: " + input + ":1: ", 0), 0u) << r.err;
}

// ---------------------------------------------------------------------------------------------------------
// Inputs that cannot be committed.

// 100 MB on one line must be neither echoed back nor take long: the message quotes only the token's start.
TEST(BadInputGenerated, HundredMegabyteLine) {
  const Scratch scratch;
  const fs::path input = scratch.work() / "long_line.obj";
  {
    std::ofstream out(input, std::ios::binary);
    out << "v 0 0 0\nv " << std::string(100'000'000, '1') << " 0 0\nv 0 1 0\nf 1 2 3\n";
  }
  const fs::path output = scratch.work() / "out.obj";
  const CommandResult remesh = scratch.run("remesh -q " + input.string() + " -o " + output.string());
  expect_error(remesh, input.string(), ":2", {"expected a finite number for the vertex's x, found '1111", "...'"});
  EXPECT_LT(remesh.err.size(), 300u);
  EXPECT_EQ(scratch.left(), Names{"long_line.obj"});
  const CommandResult stats = scratch.run("stats " + input.string());
  EXPECT_EQ(stats.err, remesh.err);
}

// A PLY header line that never ends (no newline in 100 MB).
TEST(BadInputGenerated, HundredMegabyteHeaderWithoutEnd) {
  const Scratch scratch;
  const fs::path input = scratch.write("endless.ply", "ply\nformat ascii 1.0\ncomment " + std::string(100'000'000, 'y'));
  const CommandResult r = scratch.run("stats " + input.string());
  expect_error(r, input.string(), ":3", {"file ends inside the header (no 'end_header' line)"});
}

//! Both commands fail on `path` with `fragment` after "error: PATH: ", and leave nothing behind.
void expect_unopenable(const Scratch& scratch, const fs::path& path, const std::string& fragment) {
  const Names before = scratch.left();
  const fs::path output = scratch.work() / "out.obj";
  const CommandResult remesh = scratch.run("remesh -q " + path.string() + " -o " + output.string());
  expect_error(remesh, path.string(), "", {fragment});
  EXPECT_EQ(scratch.left(), before);
  const CommandResult stats = scratch.run("stats " + path.string());
  expect_error(stats, path.string(), "", {fragment});
}

TEST(BadInputGenerated, DirectoryNamedLikeAMesh) {
  const Scratch scratch;
  fs::create_directory(scratch.work() / "folder.obj");
  expect_unopenable(scratch, scratch.work() / "folder.obj", "cannot read: it is a directory, not a mesh file");
}

TEST(BadInputGenerated, MissingFile) {
  const Scratch scratch;
  expect_unopenable(scratch, scratch.work() / "missing.off", "cannot open: no such file");
}

TEST(BadInputGenerated, PathThroughARegularFile) {
  const Scratch scratch;
  const fs::path file = scratch.write("plain.off", "not a folder");
  expect_unopenable(scratch, file / "mesh.off", "cannot open");
}

TEST(BadInputGenerated, DanglingSymlink) {
  const Scratch scratch;
  fs::create_symlink(scratch.work() / "gone.off", scratch.work() / "link.off");
  expect_unopenable(scratch, scratch.work() / "link.off", "cannot open");
}

TEST(BadInputGenerated, UnknownExtension) {
  const Scratch scratch;
  const fs::path txt = scratch.write("mesh.txt", "OFF\n");
  expect_unopenable(scratch, txt, "unknown mesh format '.txt'");
  const fs::path bare = scratch.write("mesh", "OFF\n");
  expect_unopenable(scratch, bare, "unknown mesh format (no extension)");
}

TEST(BadInputGenerated, UnreadableFile) {
  const Scratch scratch;
  const fs::path file = scratch.write("secret.off", slurp(kSample));
  fs::permissions(file, fs::perms::none);
  if (::access(file.c_str(), R_OK) == 0) {
    GTEST_SKIP() << "running as root (or with CAP_DAC_OVERRIDE): a chmod 000 file stays readable; "
                    "PathThroughARegularFile and DanglingSymlink cover unopenable paths";
  }
  expect_unopenable(scratch, file, "cannot open: Permission denied");
}

// ---------------------------------------------------------------------------------------------------------
// Nothing lost: outputs that cannot be written.

//! remesh of the sample into `output` fails with "error: cannot write OUTPUT: " and `fragment`.
CommandResult expect_unwritable(const Scratch& scratch, const fs::path& output, const std::string& fragment,
                      const std::string& shell_prefix = "") {
  const CommandResult r = scratch.run("remesh -q " + kSample + " -o " + output.string(), shell_prefix);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string prefix = "error: cannot write " + output.string() + ": ";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << "expected the prefix '" << prefix << "' in:\n" << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << "expected '" << fragment << "' in:\n" << r.err;
  return r;
}

TEST(OutputFailure, FolderDoesNotExist) {
  const Scratch scratch;
  expect_unwritable(scratch, scratch.work() / "missing" / "out.ply", "No such file or directory");
  EXPECT_EQ(scratch.left(), Names{});
}

TEST(OutputFailure, ParentIsARegularFile) {
  const Scratch scratch;
  scratch.write("plain", "keep me");
  expect_unwritable(scratch, scratch.work() / "plain" / "out.ply", "Not a directory");
  EXPECT_EQ(scratch.left(), Names{"plain"});
  EXPECT_EQ(slurp(scratch.work() / "plain"), "keep me");
}

TEST(OutputFailure, DestinationIsADirectory) {
  const Scratch scratch;
  fs::create_directory(scratch.work() / "out.ply");
  expect_unwritable(scratch, scratch.work() / "out.ply", "Is a directory");
  EXPECT_EQ(scratch.left(), Names{"out.ply"});
  EXPECT_TRUE(fs::is_empty(scratch.work() / "out.ply"));
}

TEST(OutputFailure, ReadOnlyFolder) {
  const Scratch scratch;
  fs::path folder = scratch.work() / "read_only";
  fs::create_directory(folder);
  fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(folder.c_str(), W_OK) == 0) {
    // Root writes into any mode-0500 folder; sysfs refuses new files even to root.
    folder = "/sys";
    const fs::path probe = folder / ".mesh567_probe";
    const int descriptor = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (descriptor >= 0) {
      ::close(descriptor);
      ::unlink(probe.c_str());
      GTEST_SKIP() << "running as root with a writable /sys: no read-only folder to write into";
    }
    if (!fs::is_directory(folder)) GTEST_SKIP() << "running as root without /sys: no read-only folder";
  }
  const Names before = [&] {
    Names names;
    for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
    return names;
  }();
  const CommandResult r = expect_unwritable(scratch, folder / "out.ply", "cannot create a temporary file in " + folder.string());
  EXPECT_TRUE(r.err.find("Permission denied") != std::string::npos ||
              r.err.find("Read-only file system") != std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(folder / "out.ply"));
  Names after;
  for (const auto& entry : fs::directory_iterator(folder)) after.push_back(entry.path().filename().string());
  EXPECT_EQ(after, before);
  fs::permissions(scratch.work() / "read_only", fs::perms::owner_all);
}

// A full disk, simulated: RLIMIT_FSIZE makes write() fail with EFBIG once the temporary file reaches the
// limit (SIGXFSZ, which would kill the process first, is ignored). The destination keeps its old bytes.
TEST(OutputFailure, FileSizeLimitKeepsTheOldDestination) {
  const Scratch scratch;
  const fs::path output = scratch.work() / "out.ply";
  // The limit must be smaller than the output, or the run would pass without testing anything. dash counts
  // ulimit -f in 512-byte blocks, bash in 1024-byte ones; 4 blocks is below the output either way.
  ASSERT_EQ(scratch.run("remesh -q " + kSample + " -o " + output.string()).exit_code, 0);
  ASSERT_GT(fs::file_size(output), 4u * 1024u);
  scratch.write("out.ply", "the previous result");

  expect_unwritable(scratch, output, "File too large", "trap '' XFSZ; ulimit -f 4; ");
  EXPECT_EQ(slurp(output), "the previous result");
  EXPECT_EQ(scratch.left(), Names{"out.ply"});
}

TEST(OutputFailure, BadInputKeepsTheOldDestination) {
  const Scratch scratch;
  const fs::path output = scratch.write("out.obj", "the previous result");
  const std::string input = (kCatalogue / "off_flipped_face.off").string();
  EXPECT_EQ(scratch.run("remesh -q " + input + " -o " + output.string()).exit_code, 1);
  EXPECT_EQ(slurp(output), "the previous result");
  EXPECT_EQ(scratch.left(), Names{"out.obj"});
}

// ---------------------------------------------------------------------------------------------------------
// Known bugs, reported to the owners. Each test states the correct behaviour; enable it with the fix.

// The statistics file and the mesh are both outputs: when the statistics cannot be written, no mesh is
// left behind either (and with --force the input is not replaced).
TEST(OutputFailure, FailedStatsJsonLeavesNoMesh) {
  const Scratch scratch;
  const fs::path output = scratch.work() / "out.ply";
  const CommandResult r = scratch.run("remesh -q " + kSample + " -o " + output.string() + " --stats-json " +
                            (scratch.work() / "missing" / "stats.json").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(scratch.left(), Names{});
}

TEST(OutputFailure, FailedStatsJsonWithForceKeepsTheInput) {
  const Scratch scratch;
  const fs::path input = scratch.work() / "in.off";
  fs::copy_file(kSample, input);
  const CommandResult r = scratch.run("remesh -q --force " + input.string() + " -o " + input.string() +
                                      " --stats-json " + (scratch.work() / "missing" / "stats.json").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  std::ifstream original(kSample, std::ios::binary), kept(input, std::ios::binary);
  EXPECT_TRUE(std::equal(std::istreambuf_iterator<char>(original), {}, std::istreambuf_iterator<char>(kept)));
}


// ---------------------------------------------------------------------------------------------------------
// Repair: the repairable rows remesh with --repair to valid 5-6-7 meshes of their genus, and following the
// advice of each message in turn leads to a working run.

struct Repairable {
  const char* file;
  const char* options;  //!< what it needs besides --repair
  std::size_t collapses;
  std::size_t flips;
};

class RepairableInput : public ::testing::TestWithParam<Repairable> {};

TEST_P(RepairableInput, RemeshesWithRepairToAValid567MeshOfItsGenus) {
  const Repairable& row = GetParam();
  const Scratch scratch;
  const std::string input = (kCatalogue / row.file).string();
  const std::string options = std::string(row.options) + " --repair ";
  const fs::path output = scratch.work() / "out.off";
  const fs::path stats_json = scratch.work() / "run.json";
  const CommandResult remesh =
      scratch.run("remesh -q " + options + input + " -o " + output.string() + " --stats-json " + stats_json.string());
  ASSERT_EQ(remesh.exit_code, 0) << remesh.err;
  const nlohmann::json run = nlohmann::json::parse(slurp(stats_json));
  EXPECT_EQ(run["repair"]["collapses"], row.collapses);
  EXPECT_EQ(run["repair"]["flips"], row.flips);
  EXPECT_EQ(run["repair"]["faces_before"].get<std::size_t>() - run["repair"]["faces_after"].get<std::size_t>(),
            2 * row.collapses);
  EXPECT_LE(run["repair"]["max_distance"].get<double>(), 1e-13);
  EXPECT_EQ(run["input"]["valid"], true);
  const CommandResult out = scratch.run("stats --json " + output.string());
  ASSERT_EQ(out.exit_code, 0) << out.err;
  const nlohmann::json stats = nlohmann::json::parse(out.out);
  EXPECT_EQ(stats["valid"], true) << stats["problems"].dump();
  EXPECT_EQ(stats["genus"], 0);
  EXPECT_GE(stats["min_valence"], 5);
  EXPECT_LE(stats["max_valence"], 7);

  const CommandResult repaired = scratch.run("stats --json " + options + input);
  ASSERT_EQ(repaired.exit_code, 0) << repaired.err;
  const nlohmann::json repaired_stats = nlohmann::json::parse(repaired.out);
  EXPECT_EQ(repaired_stats["valid"], true);
  EXPECT_EQ(repaired_stats["repair"], run["repair"]);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, RepairableInput,
                         ::testing::Values(Repairable{"off_repairable_cap.off", "", 0, 1},
                                           Repairable{"off_repairable_needle.off", "", 1, 0},
                                           Repairable{"obj_unwelded_and_flat.obj", "--weld", 0, 1}),
                         [](const ::testing::TestParamInfo<Repairable>& param_info) {
                           std::string name = param_info.param.file;
                           std::replace_if(name.begin(), name.end(),
                                           [](char c) { return std::isalnum(static_cast<unsigned char>(c)) == 0; }, '_');
                           return name;
                         });

//! The message after "error: PATH: ", without its newline.
std::string message_of(const CommandResult& r, const std::string& path) {
  const std::string prefix = "error: " + path + ": ";
  if (r.err.rfind(prefix, 0) != 0 || r.err.empty()) return r.err;
  return r.err.substr(prefix.size(), r.err.size() - prefix.size() - 1);
}

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

TEST(ProblemOrder, UnweldedAndFlatSaysWeldThenRepairAndStatsAgrees) {
  const Scratch scratch;
  const std::string input = (kCatalogue / "obj_unwelded_and_flat.obj").string();
  const fs::path output = scratch.work() / "out.obj";
  // As read: open (the corners are separate) with coincident positions, and one face flat.
  const CommandResult plain = scratch.run("remesh -q " + input + " -o " + output.string());
  EXPECT_EQ(plain.exit_code, 1);
  const std::string weld_first = message_of(plain, input);
  EXPECT_TRUE(ends_with(weld_first, "may just be unwelded: try --weld")) << weld_first;
  const nlohmann::json plain_stats = nlohmann::json::parse(scratch.run("stats --json " + input).out);
  ASSERT_EQ(plain_stats["problems"].size(), 2u) << plain_stats.dump();
  EXPECT_EQ(plain_stats["problems"][0], weld_first);
  EXPECT_TRUE(ends_with(plain_stats["problems"][1], "has zero area: try --repair")) << plain_stats.dump();
  // --repair alone cannot run on an open mesh: the first fix is still welding.
  const CommandResult repair_only = scratch.run("remesh -q --repair " + input + " -o " + output.string());
  EXPECT_EQ(repair_only.exit_code, 1);
  EXPECT_EQ(message_of(repair_only, input), weld_first);
  // Welded: closed, so the flat face is the first problem, with its advice.
  const CommandResult welded = scratch.run("remesh -q --weld " + input + " -o " + output.string());
  EXPECT_EQ(welded.exit_code, 1);
  const std::string repair_next = message_of(welded, input);
  EXPECT_EQ(repair_next, "face 0 (0, 1, 2) has zero area: try --repair");
  const nlohmann::json welded_stats = nlohmann::json::parse(scratch.run("stats --json --weld " + input).out);
  EXPECT_EQ(welded_stats["problems"], nlohmann::json::array({repair_next}));
  EXPECT_EQ(scratch.left(), Names{});
  // Both: it remeshes.
  const CommandResult both = scratch.run("remesh -q --weld --repair " + input + " -o " + output.string());
  EXPECT_EQ(both.exit_code, 0) << both.err;
  EXPECT_TRUE(fs::exists(output));
}

}  // namespace
