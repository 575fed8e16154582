// Reading and writing through the file system: format by extension, unreadable paths, and atomic
// replacement that never leaves a partial file or clobbers the old one.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <fstream>
#include <random>

#include "core/input_error.hpp"
#include "core/io/read_mesh.hpp"
#include "core/io/write_mesh.hpp"

namespace mesh567 {
namespace {

namespace fs = std::filesystem;

//! A fresh folder under the system's temporary directory, removed afterwards.
class IoFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("mesh567-io-" + std::to_string(std::random_device{}()));
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::string read_text(const fs::path& path) const {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void write_text(const fs::path& path, const std::string& text) const { std::ofstream(path, std::ios::binary) << text; }
  std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(folder_), {})); }

  fs::path folder_;
};

TriangleSoup triangle() {
  TriangleSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  soup.triangles = {{0, 1, 2}};
  return soup;
}

std::string error_of(const fs::path& path) {
  try {
    read_mesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FormatFromExtension, IgnoresLetterCase) {
  EXPECT_EQ(format_from_extension("a/b.OBJ"), MeshFormat::obj);
  EXPECT_EQ(format_from_extension("b.Off"), MeshFormat::off);
  EXPECT_EQ(format_from_extension("b.ply"), MeshFormat::ply);
  EXPECT_EQ(format_from_extension("b.sTl"), MeshFormat::stl);
  EXPECT_EQ(format_from_extension("b.obj.gz"), std::nullopt);
  EXPECT_EQ(format_from_extension("obj"), std::nullopt);
}

TEST_F(IoFiles, WriteThenReadEveryFormat) {
  for (const char* name : {"t.obj", "t.off", "t.ply"}) {
    write_mesh(folder_ / name, triangle());
    const ReadReport report = read_mesh(folder_ / name);
    EXPECT_EQ(report.soup, triangle()) << name;
    EXPECT_EQ(report.format, *format_from_extension(name));
  }
  EXPECT_EQ(entries(), 3U) << "temporary files were left behind";
}

TEST_F(IoFiles, ReadErrorsNameThePath) {
  EXPECT_EQ(error_of(folder_ / "missing.obj"), (folder_ / "missing.obj").string() + ": cannot open: no such file");
  fs::create_directory(folder_ / "folder.off");
  EXPECT_EQ(error_of(folder_ / "folder.off"),
            (folder_ / "folder.off").string() + ": cannot read: it is a directory, not a mesh file");
  write_text(folder_ / "mesh.xyz", "v 0 0 0\n");
  EXPECT_EQ(error_of(folder_ / "mesh.xyz"),
            (folder_ / "mesh.xyz").string() + ": unknown mesh format '.xyz'; expected .obj, .off, .ply or .stl");
  write_text(folder_ / "bad.obj", "v 0 0 0\nf 1 1 2\n");
  EXPECT_EQ(error_of(folder_ / "bad.obj"), (folder_ / "bad.obj").string() + ":2: face refers to vertex 2 but the file has 1 vertex");
}

TEST_F(IoFiles, WeldOptionMergesAnIndexedFormat) {
  write_text(folder_ / "two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nf 1 2 3\nf 4 3 2\n");
  EXPECT_EQ(read_mesh(folder_ / "two.obj").soup.positions.size(), 4U);
  ReadOptions weld;
  weld.weld = true;
  const ReadReport welded = read_mesh(folder_ / "two.obj", weld);
  EXPECT_EQ(welded.vertices_merged, 1U);
  EXPECT_EQ(welded.faces_dropped, 1U);
  EXPECT_EQ(welded.soup.triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST_F(IoFiles, WriteFailuresThrowOutputErrorAndLeaveNothingBehind) {
  const fs::path missing = folder_ / "no-such-folder" / "t.obj";
  try {
    write_mesh(missing, triangle());
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  fs::create_directory(folder_ / "taken.ply");
  EXPECT_THROW(write_mesh(folder_ / "taken.ply", triangle()), OutputError);
  EXPECT_TRUE(fs::is_directory(folder_ / "taken.ply"));
  EXPECT_THROW(write_mesh(folder_ / "t.stl", triangle()), OutputError);
  EXPECT_EQ(entries(), 1U) << "a temporary file was left behind";
}

TEST_F(IoFiles, FailureInTheMiddleOfWritingKeepsTheOldFile) {
  const fs::path target = folder_ / "old.off";
  write_text(target, "old contents");
  TriangleSoup big = triangle();
  big.positions.resize(10000, {0.125, 0.25, 0.5});
  // A file-size limit makes write() fail part way through, as a full disk would.
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    write_mesh(target, big);
  } catch (const OutputError& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  EXPECT_NE(message.find("cannot write " + target.string()), std::string::npos) << message;
  EXPECT_EQ(read_text(target), "old contents");
  EXPECT_EQ(entries(), 1U) << "the partial temporary file was left behind";
}

TEST_F(IoFiles, ReplacesAnExistingFile) {
  const fs::path target = folder_ / "old.obj";
  write_text(target, "old contents");
  write_mesh(target, triangle());
  EXPECT_EQ(read_mesh(target).soup, triangle());
  EXPECT_EQ(entries(), 1U);
}

}  // namespace
}  // namespace mesh567
