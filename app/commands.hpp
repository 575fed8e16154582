#pragma once
// Each subcommand registers itself on the top-level app; its callback does the work and throws
// InputError / OutputError for main() to report.

#include <CLI/CLI.hpp>

namespace mesh567::app {

//! Thrown by a command whose answer is "no" once it has printed why (check): exit 1, nothing more said.
struct ConditionsFailed {};

void add_stats_command(CLI::App& app);
void add_remesh_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_features_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_check_command(CLI::App& app);

}  // namespace mesh567::app
