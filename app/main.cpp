// The mesh567 command-line tool: parse options, call the library, report. Exit codes: 0 success,
// 1 bad input or failed output, 2 usage error.
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"mesh567: turn closed triangle meshes into 5-6-7 meshes"};
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return 0;
}
