// The mesh567 command-line tool: parse options, call the library, report.
// Exit codes: 0 success, 1 bad input or failed output, 2 usage error.
#include <csignal>
#include <exception>
#include <iostream>

#include "app/commands.hpp"
#include "core/input_error.hpp"
#include "core/io/write_mesh.hpp"

int main(int argc, char** argv) {
  // A file-size limit must surface as a write error (EFBIG) that the atomic writer cleans up after, not
  // as a signal that kills the process with a temporary file left behind.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"mesh567: turn closed triangle meshes of any genus into 5-6-7 meshes"};
  app.set_version_flag("--version", "mesh567 " MESH567_VERSION);
  app.require_subcommand(1);
  mesh567::app::add_stats_command(app);
  mesh567::app::add_remesh_command(app);
  mesh567::app::add_compare_command(app);
  mesh567::app::add_features_command(app);
  mesh567::app::add_render_command(app);
  mesh567::app::add_generate_command(app);
  mesh567::app::add_check_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  } catch (const mesh567::app::ConditionsFailed&) {
    return 1;
  } catch (const mesh567::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  } catch (const mesh567::OutputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
