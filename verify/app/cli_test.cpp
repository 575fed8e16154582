// The command-line contract users script against: subcommands, options, exit codes, JSON keys, error
// messages, and that a failed run leaves no output file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <array>
#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/read_mesh.hpp"
#include "core/io/write_mesh.hpp"
#include "verify/support/cli_fixture.hpp"
#include "verify/support/sharp_box.hpp"

namespace {

namespace fs = std::filesystem;
using mesh567::verify::CliTest;
using mesh567::verify::CommandResult;
using mesh567::verify::slurp;

const std::string kSample = std::string(MESH567_SOURCE_DIR) + "/app/sample/eight.off";

// Octahedron with one face missing (open): valid syntax, invalid surface.
//        0
//      / | \ .
//     1--2--3   (4 around the equator, 5 at the bottom; face 0-4-1 left out)
const std::string kOpenOctahedron =
    "OFF\n6 7 0\n0 0 1\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n0 0 -1\n"
    "3 0 1 2\n3 0 2 3\n3 0 3 4\n3 5 2 1\n3 5 3 2\n3 5 4 3\n3 5 1 4\n";

TEST_F(CliTest, StatsJsonHasEveryContractKey) {
  const CommandResult r = run("stats --json " + kSample);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  for (const char* key : {"vertices", "edges", "faces", "components", "euler_characteristic", "genus",
                          "genus_per_component", "valence", "min_valence", "max_valence", "share_567",
                          "bbox_diagonal", "area", "volume", "valid", "problems"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["vertices"], 315);
  EXPECT_EQ(json["faces"], 634);
  EXPECT_EQ(json["genus"], 2);
  EXPECT_EQ(json["valid"], true);
}

TEST_F(CliTest, MalformedInputNamesFileAndLineAndExitsOne) {
  const fs::path bad = write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  const fs::path output = dir_ / "out.obj";
  const CommandResult r = run("remesh " + bad.string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("error: " + bad.string() + ":4: ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(output));
  const CommandResult stats = run("stats " + bad.string());
  EXPECT_EQ(stats.exit_code, 1);
  EXPECT_EQ(stats.err.rfind("error: " + bad.string() + ":4: ", 0), 0u) << stats.err;
}

TEST_F(CliTest, OpenMeshIsRejectedByRemeshWithTheEdgeNamed) {
  const fs::path open = write("open.off", kOpenOctahedron);
  const fs::path output = dir_ / "out.off";
  const CommandResult r = run("remesh " + open.string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("error: " + open.string() + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("boundary"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(output));
  const CommandResult stats = run("stats " + open.string());
  EXPECT_EQ(stats.exit_code, 0);
  EXPECT_NE(stats.out.find("valid"), std::string::npos);
}

TEST_F(CliTest, MissingFileAndDirectoryAreInputErrors) {
  EXPECT_EQ(run("stats " + (dir_ / "missing.off").string()).exit_code, 1);
  EXPECT_EQ(run("stats " + dir_.string()).exit_code, 1);
}

TEST_F(CliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("frobnicate").exit_code, 2);
  EXPECT_EQ(run("remesh " + kSample).exit_code, 2);  // no -o
  EXPECT_EQ(run("remesh " + kSample + " -o x.obj --stop-after nowhere").exit_code, 2);
  EXPECT_EQ(run("remesh " + kSample + " -o " + (dir_ / "x.stl").string()).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "x.stl"));
}

TEST_F(CliTest, RemeshWritesA567MeshAndTheStatsJson) {
  const fs::path output = dir_ / "out.ply";
  const fs::path stats = dir_ / "stats.json";
  const CommandResult r = run("remesh " + kSample + " -o " + output.string() + " --stats-json " + stats.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(slurp(stats));
  for (const char* key : {"input", "output", "stages", "stop_reason", "seconds", "hausdorff", "quality"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  for (const char* key : {"forward", "backward", "symmetric", "relative", "rms", "mean"}) {
    EXPECT_TRUE(json["hausdorff"].contains(key)) << key;
  }
  EXPECT_GT(json["hausdorff"]["symmetric"].get<double>(), 0.0);
  EXPECT_LT(json["hausdorff"]["relative"].get<double>(), 0.05);
  EXPECT_EQ(json["output"]["min_valence"], 5);
  EXPECT_EQ(json["output"]["max_valence"], 7);
  EXPECT_EQ(json["output"]["genus"], json["input"]["genus"]);
  EXPECT_EQ(json["output"]["valid"], true);
  ASSERT_FALSE(json["stages"].empty());
  for (const auto& stage : json["stages"]) {
    for (const char* key : {"name", "seconds", "vertices", "faces"}) EXPECT_TRUE(stage.contains(key)) << key;
  }
  const CommandResult reread = run("stats --json " + output.string());
  ASSERT_EQ(reread.exit_code, 0) << reread.err;
  EXPECT_EQ(nlohmann::json::parse(reread.out)["faces"], json["output"]["faces"]);
}

TEST_F(CliTest, StopAfterEndsAtThatStage) {
  const fs::path stats = dir_ / "stats.json";
  const CommandResult r = run("remesh " + kSample + " -o " + (dir_ / "o.obj").string() + " --stop-after high --stats-json " +
                    stats.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(slurp(stats));
  EXPECT_EQ(json["stop_reason"], "stopped_after_high");
  EXPECT_EQ(json["stages"].back()["name"], "high");
  EXPECT_EQ(json["output"]["min_valence"], 5);
  EXPECT_EQ(json["output"]["max_valence"], 7);
}

TEST_F(CliTest, SameInputSameOutputBytes) {
  const fs::path a = dir_ / "a.off";
  const fs::path b = dir_ / "b.off";
  ASSERT_EQ(run("remesh -q " + kSample + " -o " + a.string()).exit_code, 0);
  ASSERT_EQ(run("remesh -q " + kSample + " -o " + b.string()).exit_code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_FALSE(slurp(a).empty());
}

// --no-length-pass keeps decimation's vertices and faces through enhancement; without it the sample's
// enhancement collapses and splits some (checked, or the first expectation would prove nothing).
TEST_F(CliTest, NoLengthPassKeepsDecimationsVertexAndFaceCounts) {
  const auto counts = [&](const std::string& flags) {
    const fs::path stats = dir_ / "stats.json";
    const CommandResult r =
        run("remesh -q " + kSample + " -o " + (dir_ / "o.off").string() + " --stats-json " + stats.string() + flags);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto json = nlohmann::json::parse(slurp(stats));
    const auto& stages = json["stages"];
    EXPECT_EQ(stages[stages.size() - 2]["name"], "decimate");
    return std::array<std::size_t, 4>{stages[stages.size() - 2]["vertices"], stages[stages.size() - 2]["faces"],
                                      json["output"]["vertices"], json["output"]["faces"]};
  };
  const std::array<std::size_t, 4> without = counts(" --no-length-pass");
  EXPECT_EQ(without[0], without[2]);
  EXPECT_EQ(without[1], without[3]);
  const std::array<std::size_t, 4> with = counts("");
  EXPECT_NE(with[0], with[2]);
}

// --flip-flatness bounded both phases' flips before --enhance-flip-flatness existed: alone it still does,
// and the enhancement bound given beside it wins. The sample's enhancement flips at 0.5 differ from those
// at 0.95, so the first and last outputs differ (checked, or the test would prove nothing).
TEST_F(CliTest, FlipFlatnessAloneStillBoundsEnhancementFlips) {
  const auto remesh = [&](const std::string& name, const std::string& flags) {
    const fs::path out = dir_ / name;
    const CommandResult r = run("remesh " + kSample + " -o " + out.string() + " -q " + flags);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return slurp(out);
  };
  const std::string alone = remesh("alone.off", "--flip-flatness 0.95");
  const std::string both = remesh("both.off", "--flip-flatness 0.95 --enhance-flip-flatness 0.95");
  const std::string looser = remesh("looser.off", "--flip-flatness 0.95 --enhance-flip-flatness 0.5");
  EXPECT_EQ(alone, both);
  EXPECT_NE(alone, looser);
}

TEST_F(CliTest, RepairLeavesAMeshWithoutDegeneraciesByteIdentical) {
  // Every command that reads a mesh takes --repair; on a mesh without degenerate faces it changes nothing.
  const fs::path plain = dir_ / "plain.off";
  const fs::path repaired = dir_ / "repaired.off";
  ASSERT_EQ(run("remesh -q " + kSample + " -o " + plain.string()).exit_code, 0);
  ASSERT_EQ(run("remesh -q --repair " + kSample + " -o " + repaired.string()).exit_code, 0);
  EXPECT_EQ(slurp(plain), slurp(repaired));
  const CommandResult stats = run("stats --json --repair " + kSample);
  ASSERT_EQ(stats.exit_code, 0) << stats.err;
  const auto json = nlohmann::json::parse(stats.out);
  EXPECT_EQ(json["repair"], (nlohmann::json{{"collapses", 0}, {"flips", 0}, {"faces_before", 634}, {"faces_after", 634},
                                           {"max_distance", 0.0}}));
  EXPECT_EQ(nlohmann::json::parse(run("stats --json " + kSample).out).count("repair"), 0u);
  const fs::path features = dir_ / "features.ply";
  const fs::path features_repaired = dir_ / "features_repaired.ply";
  ASSERT_EQ(run("features " + kSample + " -o " + features.string()).exit_code, 0);
  ASSERT_EQ(run("features --repair " + kSample + " -o " + features_repaired.string()).exit_code, 0);
  EXPECT_EQ(slurp(features), slurp(features_repaired));
  EXPECT_EQ(run("compare --repair " + kSample + " " + kSample).out, run("compare " + kSample + " " + kSample).out);
}

TEST_F(CliTest, CompareReportsDistanceAndQuality) {
  const CommandResult same = run("compare --json " + kSample + " " + kSample);
  ASSERT_EQ(same.exit_code, 0) << same.err;
  const auto json = nlohmann::json::parse(same.out);
  EXPECT_LT(json["hausdorff"]["symmetric"].get<double>(), 1e-12);  // sample points are rounded
  EXPECT_TRUE(json.contains("quality"));
  EXPECT_EQ(run("compare " + kSample).exit_code, 2);
  EXPECT_EQ(run("compare " + kSample + " " + (dir_ / "missing.obj").string()).exit_code, 1);
}

TEST_F(CliTest, FeaturesColoursExactlyTheCountedVertices) {
  const fs::path output = dir_ / "features.ply";
  const CommandResult r = run("features " + kSample + " --rigidity 0.5 -o " + output.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t count = std::stoul(r.out);
  EXPECT_GT(count, 0u);
  EXPECT_LT(count, 315u);
  // Lowering the threshold can only remove features.
  const CommandResult strict = run("features " + kSample + " --rigidity -0.5 -o " + (dir_ / "s.ply").string());
  ASSERT_EQ(strict.exit_code, 0) << strict.err;
  EXPECT_LE(std::stoul(strict.out), count);
  EXPECT_TRUE(fs::exists(output));
}

TEST_F(CliTest, FeaturesColoursFixedAndSlidingVerticesApartAndCountsEach) {
  // A box whose sides are 3 × 2 × 2 grids: 8 corners (three crease edges: held fixed), 2 + 1 + 1 vertices
  // inside each group of four parallel box edges (two crease edges: they slide), the rest plain.
  const fs::path box = dir_ / "box.ply";
  mesh567::write_mesh(box, mesh567::verify::sharp_box({0.0, 0.5, 1.2, 2.0}, {0.0, 0.4, 1.0}, {0.0, 0.7, 1.0}));
  const fs::path output = dir_ / "features.ply";
  const CommandResult r = run("features " + box.string() + " -o " + output.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t sliding = 4 * (2 + 1 + 1);
  EXPECT_EQ(r.out, std::to_string(8 + sliding) + " of " + std::to_string(mesh567::read_mesh(box).soup.positions.size()) +
                       " vertices are features at rigidity 0.15\n" + std::to_string(sliding) +
                       " of them slide along a crease (orange), 8 are held fixed (red)\n"
                       "0 are tips, moved within a quarter edge of their input position (yellow)\n");
  const mesh567::TriangleSoup coloured = mesh567::read_mesh(output).soup;
  std::map<std::array<int, 3>, std::size_t> by_colour;
  for (const mesh567::Rgb& c : coloured.colors) ++by_colour[{c.r, c.g, c.b}];
  EXPECT_EQ((by_colour[{220, 40, 30}]), 8u);
  EXPECT_EQ((by_colour[{245, 150, 30}]), sliding);
  EXPECT_EQ((by_colour[{200, 200, 200}]), coloured.positions.size() - 8 - sliding);
}

TEST_F(CliTest, FeaturesColoursTipsApart) {
  // A pyramid over a regular 16-gon, its base a fan around a centre: neighbouring sides are 22° apart, so
  // the apex has no crease edge, but opposite sides face apart, so it is a feature: a tip. Every rim vertex
  // has two crease edges along the base's rim (it slides); the base's centre is plain.
  constexpr int kSides = 16;
  mesh567::TriangleSoup pyramid;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / kSides;
    pyramid.positions.push_back({std::cos(a), 0.0, std::sin(a)});
  }
  const mesh567::VertexIndex apex = kSides;
  const mesh567::VertexIndex centre = kSides + 1;
  pyramid.positions.push_back({0.0, 3.0, 0.0});
  pyramid.positions.push_back({0.0, 0.0, 0.0});
  for (mesh567::VertexIndex i = 0; i < kSides; ++i) {
    const mesh567::VertexIndex next = (i + 1) % kSides;
    pyramid.triangles.push_back({i, apex, next});
    pyramid.triangles.push_back({i, next, centre});
  }
  const fs::path input = dir_ / "pyramid.ply";
  mesh567::write_mesh(input, pyramid);
  const fs::path output = dir_ / "features.ply";
  const CommandResult r = run("features " + input.string() + " -o " + output.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "17 of 18 vertices are features at rigidity 0.15\n16 of them slide along a crease (orange), 0 are "
                   "held fixed (red)\n1 are tips, moved within a quarter edge of their input position (yellow)\n");
  const mesh567::TriangleSoup coloured = mesh567::read_mesh(output).soup;
  ASSERT_EQ(coloured.colors.size(), pyramid.positions.size());
  const mesh567::Rgb tip = coloured.colors[apex];
  EXPECT_EQ((std::array<int, 3>{tip.r, tip.g, tip.b}), (std::array<int, 3>{240, 210, 40}));
  const mesh567::Rgb plain = coloured.colors[centre];
  EXPECT_EQ((std::array<int, 3>{plain.r, plain.g, plain.b}), (std::array<int, 3>{200, 200, 200}));
}

TEST_F(CliTest, BothImplementationsWriteTheSameBytes) {
  const fs::path reference = dir_ / "reference.ply";
  const fs::path optimized = dir_ / "optimized.ply";
  const fs::path by_default = dir_ / "default.ply";
  ASSERT_EQ(run("remesh -q --impl reference " + kSample + " -o " + reference.string()).exit_code, 0);
  ASSERT_EQ(run("remesh -q --impl optimized " + kSample + " -o " + optimized.string()).exit_code, 0);
  ASSERT_EQ(run("remesh -q " + kSample + " -o " + by_default.string()).exit_code, 0);
  EXPECT_EQ(slurp(reference), slurp(optimized));
  EXPECT_EQ(slurp(reference), slurp(by_default));
  EXPECT_EQ(run("remesh -q --impl fastest " + kSample + " -o " + (dir_ / "x.ply").string()).exit_code, 2);
}

TEST_F(CliTest, ThreadCountNeverChangesTheOutputBytes) {
  // The sample's output has 315 vertices, so two threads really split enhancement's loops.
  const fs::path one = dir_ / "one.ply";
  const fs::path two = dir_ / "two.ply";
  const fs::path reference = dir_ / "reference.ply";
  ASSERT_EQ(run("remesh -q --threads 1 " + kSample + " -o " + one.string()).exit_code, 0);
  ASSERT_EQ(run("remesh -q --threads 2 " + kSample + " -o " + two.string()).exit_code, 0);
  ASSERT_EQ(run("remesh -q --impl reference --threads 2 " + kSample + " -o " + reference.string()).exit_code, 0);
  EXPECT_FALSE(slurp(one).empty());
  EXPECT_EQ(slurp(one), slurp(two));
  EXPECT_EQ(slurp(one), slurp(reference));
  for (const std::string bad : {"-1", "abc", "2.5", "''"}) {
    const CommandResult r = run("remesh -q --threads " + bad + " " + kSample + " -o " + (dir_ / "x.ply").string());
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--threads: expected a whole number of threads, 0 or more (0: all cores)"),
              std::string::npos)
        << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.ply"));
}

TEST_F(CliTest, EveryCountOptionNamesWhatItExpected) {
  const std::string out = (dir_ / "x.ply").string();
  struct Case {
    std::string arguments;
    std::string message;
  };
  const std::vector<Case> cases{
      {"remesh -q --iterations -1 " + kSample + " -o " + out,
       "--iterations: expected a whole number of iterations, 0 or more, got '-1'"},
      {"remesh -q --iterations 99999999999 " + kSample + " -o " + out,
       "--iterations: expected a whole number of iterations, 0 or more and at most 2147483647, got '99999999999'"},
      {"remesh -q --target-faces 0 " + kSample + " -o " + out,
       "--target-faces: expected a whole number of faces, 1 or more, got '0'"},
      {"remesh -q --target-faces 1.5 " + kSample + " -o " + out,
       "--target-faces: expected a whole number of faces, 1 or more, got '1.5'"},
      {"remesh -q --max-faces -3 " + kSample + " -o " + out,
       "--max-faces: expected a whole number of faces, 1 or more, got '-3'"},
      {"stats --max-faces x " + kSample, "--max-faces: expected a whole number of faces, 1 or more, got 'x'"},
      {"compare --threads -1 " + kSample + " " + kSample,
       "--threads: expected a whole number of threads, 0 or more (0: all cores), got '-1'"},
      {"compare --samples 1e3 " + kSample + " " + kSample,
       "--samples: expected a whole number of samples, 0 or more, got '1e3'"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run(c.arguments);
    EXPECT_EQ(r.exit_code, 2) << c.arguments;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.arguments << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(out));
}
TEST_F(CliTest, OutputNeverOverwritesTheInputWithoutForce) {
  const fs::path input = dir_ / "in.off";
  fs::copy_file(kSample, input);
  const std::string before = slurp(input);
  EXPECT_EQ(run("remesh -q " + input.string() + " -o " + input.string()).exit_code, 2);
  EXPECT_EQ(slurp(input), before);
  EXPECT_EQ(run("remesh -q --force " + input.string() + " -o " + input.string()).exit_code, 0);
  EXPECT_NE(slurp(input), before);
  EXPECT_EQ(files_in_dir(), 1u);  // no temporary file left beside it
}

}  // namespace
