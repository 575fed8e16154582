#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/input_options.hpp"
#include "core/mesh_stats.hpp"

namespace mesh567::app {
namespace {

struct StatsArguments {
  std::string input;
  bool json = false;
  InputArguments input_options;
};

void run_stats(const StatsArguments& args) {
  const LoadedInput input = load_command_input(args.input, args.input_options, false);
  MeshStats stats = compute_stats(input.soup);
  // A file's statistics say whether remesh would take it (validate_input), in the order of the fixes and
  // with the advice remesh gives.
  stats.valid = input.validation.valid;
  stats.problems.clear();
  for (const Problem& problem : input.validation.details) stats.problems.push_back(with_advice(problem, args.input_options));
  if (args.json) {
    nlohmann::json json = to_json(stats);
    if (input.repair) json["repair"] = to_json(*input.repair);
    std::cout << json.dump(2) << '\n';
  } else {
    std::cout << to_text(stats);
  }
}

}  // namespace

void add_stats_command(CLI::App& app) {
  auto args = std::make_shared<StatsArguments>();
  CLI::App* command = app.add_subcommand("stats", "Print a mesh's size, topology, valences, geometry and validity");
  command->add_option("FILE", args->input, "Mesh to inspect (.obj .off .ply .stl)")->required();
  command->add_flag("--json", args->json, "Print the statistics as JSON");
  add_input_options(*command, args->input_options);
  command->callback([args] { run_stats(*args); });
}

}  // namespace mesh567::app
