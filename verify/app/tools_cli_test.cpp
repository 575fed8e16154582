// The tools around remesh: render, generate, check, --version and the help texts.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "verify/support/cli_fixture.hpp"

namespace mesh567::verify {
namespace {

namespace fs = std::filesystem;

const std::string kSample = std::string(MESH567_SOURCE_DIR) + "/app/sample/eight.off";

TEST_F(CliTest, RenderWritesTheSamePngTwice) {
  const fs::path a = dir_ / "a.png";
  const fs::path b = dir_ / "b.png";
  ASSERT_EQ(run("render " + kSample + " -o " + a.string() + " --edges --size 320 240").exit_code, 0);
  ASSERT_EQ(run("render " + kSample + " -o " + b.string() + " --edges --size 320 240").exit_code, 0);
  const std::string bytes = slurp(a);
  EXPECT_EQ(bytes.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(bytes, slurp(b));
  for (const char* scheme : {"features", "quality", "none"}) {
    const fs::path other = dir_ / (std::string(scheme) + ".png");
    ASSERT_EQ(run("render " + kSample + " -o " + other.string() + " --size 320 240 --color " + scheme).exit_code, 0);
    EXPECT_NE(slurp(other), bytes) << scheme;
  }
}

TEST_F(CliTest, RenderOfBadInputFailsWithoutAFile) {
  const fs::path output = dir_ / "out.png";
  const fs::path bad = write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  CommandResult r = run("render " + bad.string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("error: " + bad.string() + ":4: ", 0), 0u) << r.err;
  r = run("render " + (dir_ / "missing.off").string() + " -o " + output.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.off"), std::string::npos) << r.err;
  r = run("render " + kSample + " -o " + (dir_ / "out.jpg").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("must end in .png"), std::string::npos) << r.err;
  r = run("render " + kSample + " -o " + output.string() + " --color rainbow");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected one of valence, features, quality or none, got 'rainbow'"), std::string::npos)
      << r.err;
  r = run("render " + kSample + " -o " + (dir_ / "no" / "such" / "dir.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(files_in_dir(), 1u);  // bad.obj only
}

TEST_F(CliTest, GenerateIsValidAndOneMeshPerSeed) {
  struct Case {
    std::string arguments;
    long genus;
    long components;
  };
  for (const Case& c :
       {Case{"--family random --genus 0 --faces 500", 0, 1}, Case{"--genus 1 --faces 500", 1, 1},
        Case{"--genus 3 --faces 800", 3, 1}, Case{"--family tetrahedron", 0, 1}, Case{"--family octahedron", 0, 1},
        Case{"--family icosahedron", 0, 1}, Case{"--family bipyramid --faces 60", 0, 1},
        Case{"--family low-cluster --genus 1", 1, 1}, Case{"--family high-cluster --genus 2 --faces 400", 2, 1}}) {
    const fs::path a = dir_ / "a.off";
    const fs::path b = dir_ / "b.off";
    ASSERT_EQ(run("generate -o " + a.string() + " --seed 5 " + c.arguments).exit_code, 0) << c.arguments;
    ASSERT_EQ(run("generate -o " + b.string() + " --seed 5 " + c.arguments).exit_code, 0) << c.arguments;
    EXPECT_EQ(slurp(a), slurp(b)) << c.arguments;
    const CommandResult stats = run("stats --json " + a.string());
    ASSERT_EQ(stats.exit_code, 0);
    const auto json = nlohmann::json::parse(stats.out);
    EXPECT_EQ(json["valid"], true) << c.arguments << ": " << json["problems"];
    EXPECT_EQ(json["genus"], c.genus) << c.arguments;
    EXPECT_EQ(json["components"], c.components) << c.arguments;
  }
  const fs::path one = dir_ / "one.ply";
  const fs::path two = dir_ / "two.ply";
  ASSERT_EQ(run("generate -o " + one.string() + " --genus 2 --seed 1").exit_code, 0);
  ASSERT_EQ(run("generate -o " + two.string() + " --genus 2 --seed 2").exit_code, 0);
  EXPECT_NE(slurp(one), slurp(two));
  const fs::path several = dir_ / "several.obj";
  ASSERT_EQ(run("generate -o " + several.string() + " --family components --genus 2 --seed 4").exit_code, 0);
  const auto json = nlohmann::json::parse(run("stats --json " + several.string()).out);
  EXPECT_EQ(json["valid"], true);
  EXPECT_GE(json["components"], 2);
  const CommandResult bad = run("generate -o " + (dir_ / "x.off").string() + " --family cube");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("expected one of random, tetrahedron"), std::string::npos) << bad.err;
}

TEST_F(CliTest, CheckPassesARemeshAndNamesEachFailedCondition) {
  const fs::path in = dir_ / "in.off";
  const fs::path out = dir_ / "out.off";
  ASSERT_EQ(run("generate -o " + in.string() + " --genus 2 --faces 700 --seed 7").exit_code, 0);
  ASSERT_EQ(run("remesh -q " + in.string() + " -o " + out.string()).exit_code, 0);
  CommandResult r = run("check --samples 20000 " + in.string() + " " + out.string() + " --max-hausdorff 0.05");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("passed"), std::string::npos) << r.out;

  // The input against itself: same surface and genus, but its valences are not all 5-7.
  r = run("check --samples 20000 " + in.string() + " " + in.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("FAILED valence_567: vertex "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ok     genus"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ok     hausdorff"), std::string::npos) << r.out;

  r = run("check --samples 20000 " + in.string() + " " + out.string() + " --max-hausdorff 0 --json");
  EXPECT_EQ(r.exit_code, 1);
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["passed"], false);
  ASSERT_EQ(json["conditions"].size(), 4u);
  EXPECT_EQ(json["conditions"][3]["name"], "hausdorff");
  EXPECT_EQ(json["conditions"][3]["passed"], false);
  EXPECT_NE(json["conditions"][3]["detail"].get<std::string>().find("farthest at"), std::string::npos);
  EXPECT_TRUE(json.contains("hausdorff"));

  // Another genus, and an open output: each condition named with its first offending element.
  const fs::path torus = dir_ / "torus.off";
  ASSERT_EQ(run("generate -o " + torus.string() + " --genus 1 --faces 1500").exit_code, 0);
  r = run("check --samples 20000 " + in.string() + " " + torus.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("FAILED genus: genus per component [1], IN's [2]"), std::string::npos) << r.out;
  const fs::path open = write("open.off",
                              "OFF\n6 7 0\n0 0 1\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n0 0 -1\n"
                              "3 0 1 2\n3 0 2 3\n3 0 3 4\n3 5 2 1\n3 5 3 2\n3 5 4 3\n3 5 1 4\n");
  r = run("check --samples 20000 " + in.string() + " " + open.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("FAILED valid: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("boundary"), std::string::npos) << r.out;
  // A bad IN is bad input, as everywhere.
  r = run("check --samples 20000 " + open.string() + " " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("error: " + open.string()), std::string::npos) << r.err;
}

TEST_F(CliTest, VersionAndReadableHelp) {
  CommandResult r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("mesh567 ", 0), 0u) << r.out;
  r = run("remesh --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--stop-after low|subdivide|high|decimate"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("ENUM"), std::string::npos) << r.out;
  r = run("remesh " + kSample + " -o " + (dir_ / "x.off").string() + " --stop-after middle");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--stop-after: expected one of low, subdivide, high or decimate, got 'middle'"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace mesh567::verify
