#include <cstdint>
#include <iostream>
#include <limits>
#include <string>

#include "app/commands.hpp"
#include "app/whole_number.hpp"
#include "core/io/read_mesh.hpp"
#include "core/mesh_stats.hpp"
#include "core/validate.hpp"

namespace mesh567::app {
namespace {

struct StatsArguments {
  std::string input;
  bool json = false;
  bool weld = false;
  std::uint64_t max_faces = ReadOptions{}.max_faces;
};

void run_stats(const StatsArguments& args) {
  ReadOptions read_options;
  read_options.weld = args.weld;
  read_options.max_faces = args.max_faces;
  ReadReport report = read_mesh(args.input, read_options);
  const std::size_t dropped = drop_unreferenced_vertices(report.soup);
  MeshStats stats = compute_stats(report.soup);
  // A file's statistics say whether remesh would take it: also faces too thin to refine (validate_input).
  if (ValidationReport input_check = validate_input(report.soup); stats.valid && !input_check.valid) {
    stats.valid = false;
    stats.problems = std::move(input_check.problems);
  }
  if (args.json) {
    std::cout << to_json(stats).dump(2) << '\n';
  } else {
    std::cout << to_text(stats);
  }
  // Notes go to stderr so that --json output stays machine-readable.
  if (report.polygons_triangulated > 0) {
    std::cerr << "note: " << args.input << ": " << report.polygons_triangulated << " polygons triangulated\n";
  }
  if (report.vertices_merged > 0 || report.faces_dropped > 0) {
    std::cerr << "note: " << args.input << ": welding merged " << report.vertices_merged << " vertices and dropped "
              << report.faces_dropped << " collapsed faces\n";
  }
  if (dropped > 0) {
    std::cerr << "note: " << args.input << ": " << dropped << " unreferenced vertices dropped\n";
  }
}

}  // namespace

void add_stats_command(CLI::App& app) {
  auto args = std::make_shared<StatsArguments>();
  CLI::App* command = app.add_subcommand("stats", "Print a mesh's size, topology, valences, geometry and validity");
  command->add_option("FILE", args->input, "Mesh to inspect (.obj .off .ply .stl)")->required();
  command->add_flag("--json", args->json, "Print the statistics as JSON");
  command->add_flag("--weld", args->weld, "Merge exactly coincident vertices of indexed formats first");
  command->add_option("--max-faces", args->max_faces, "Reject inputs declaring more faces than this")
      ->transform(whole_number("faces", "", 1, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  command->callback([args] { run_stats(*args); });
}

}  // namespace mesh567::app
