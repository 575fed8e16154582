#pragma once
// Each subcommand registers itself on the top-level app; its callback does the work and throws
// InputError / OutputError for main() to report.

#include <CLI/CLI.hpp>

namespace mesh567::app {

void add_stats_command(CLI::App& app);
void add_remesh_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_features_command(CLI::App& app);

}  // namespace mesh567::app
