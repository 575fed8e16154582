// The progress display: off a terminal only the per-stage lines, with -q nothing, and on a terminal a live
// line that never changes stdout's statistics, the output bytes or the JSON.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "verify/support/cli_fixture.hpp"

namespace mesh567::verify {
namespace {

namespace fs = std::filesystem;

const std::string kSample = std::string(MESH567_SOURCE_DIR) + "/app/sample/eight.off";

//! The run's JSON without what differs from run to run (the times).
nlohmann::json without_times(nlohmann::json json) {
  json.erase("seconds");
  for (auto& stage : json["stages"]) stage.erase("seconds");
  return json;
}

TEST_F(CliTest, OffATerminalOnlyTheStageLines) {
  const fs::path output = dir_ / "out.ply";
  const CommandResult r = run("remesh " + kSample + " -o " + output.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos);
  const std::regex stage_line(
      R"((low|subdivide|high|decimate|enhance) +[0-9]+\.[0-9]{3} s +[0-9]+ vertices +[0-9]+ faces)");
  std::istringstream lines(r.err);
  std::size_t count = 0;
  for (std::string line; std::getline(lines, line); ++count) EXPECT_TRUE(std::regex_match(line, stage_line)) << line;
  EXPECT_EQ(count, 5u) << r.err;
  const CommandResult quiet = run("remesh -q " + kSample + " -o " + (dir_ / "quiet.ply").string());
  ASSERT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(quiet.out, "");
  EXPECT_EQ(slurp(output), slurp(dir_ / "quiet.ply"));
}

// `script` (util-linux) runs the command on a pseudo-terminal, so stderr is a terminal as in an interactive
// shell; what the terminal received lands in the typescript file.
TEST_F(CliTest, OnATerminalTheLiveLineChangesNoOutput) {
  const fs::path plain = dir_ / "plain.ply";
  const fs::path plain_json = dir_ / "plain.json";
  const CommandResult piped =
      run("remesh " + kSample + " -o " + plain.string() + " --stats-json " + plain_json.string());
  ASSERT_EQ(piped.exit_code, 0) << piped.err;

  const fs::path live = dir_ / "live.ply";
  const fs::path live_json = dir_ / "live.json";
  const fs::path typescript = dir_ / "typescript.txt";
  const fs::path live_stdout = dir_ / "live_stdout.txt";
  // stdout goes to a file (not the terminal), so it can be compared; stderr stays on the terminal.
  const std::string inner = std::string(MESH567_CLI) + " remesh " + kSample + " -o " + live.string() +
                            " --stats-json " + live_json.string() + " >" + live_stdout.string();
  const int status = std::system(("script -qec '" + inner + "' " + typescript.string() + " >/dev/null").c_str());
  ASSERT_EQ(status, 0);
  const std::string terminal = slurp(typescript);
  EXPECT_NE(terminal.find("\r"), std::string::npos) << terminal;
  EXPECT_NE(terminal.find("\x1b[K"), std::string::npos) << terminal;
  EXPECT_NE(terminal.find("enhance "), std::string::npos) << terminal;
  EXPECT_EQ(slurp(live), slurp(plain));
  EXPECT_EQ(slurp(live_stdout), piped.out);
  EXPECT_EQ(without_times(nlohmann::json::parse(slurp(live_json))),
            without_times(nlohmann::json::parse(slurp(plain_json))));

  // -q on a terminal: nothing at all.
  const fs::path quiet_typescript = dir_ / "quiet.txt";
  const std::string quiet = std::string(MESH567_CLI) + " remesh -q " + kSample + " -o " + (dir_ / "q.ply").string();
  ASSERT_EQ(std::system(("script -qec '" + quiet + "' " + quiet_typescript.string() + " >/dev/null").c_str()), 0);
  EXPECT_EQ(slurp(quiet_typescript).find('\x1b'), std::string::npos);
  EXPECT_EQ(slurp(dir_ / "q.ply"), slurp(plain));
}

}  // namespace
}  // namespace mesh567::verify
