#include "app/input_options.hpp"

#include <iostream>
#include <limits>

#include "app/whole_number.hpp"
#include "core/input/invalid_mesh_error.hpp"

namespace mesh567::app {

void add_input_options(CLI::App& command, InputArguments& args) {
  command.add_flag("--weld", args.weld, "Merge exactly coincident vertices of indexed formats first");
  command.add_flag("--repair", args.repair,
                   "Remove flat and too-thin faces by edge collapses and flips onto input positions first");
  command.add_option("--max-faces", args.max_faces, "Reject inputs declaring more faces than this")
      ->transform(whole_number("faces", "", 1, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
}

std::string with_advice(const Problem& problem, const InputArguments& args) {
  if (problem.kind == ProblemKind::boundary_edge && problem.coincident && !args.weld) return problem.message + ": try --weld";
  if (repairable(problem.kind) && !args.repair) return problem.message + ": try --repair";
  return problem.message;
}

nlohmann::json to_json(const RepairReport& report) {
  return {{"collapses", report.collapses},
          {"flips", report.flips},
          {"faces_before", report.faces_before},
          {"faces_after", report.faces_after},
          {"max_distance", report.max_distance}};
}

namespace {

void print_notes(const std::string& path, const LoadedInput& input) {
  if (input.read.polygons_triangulated > 0) {
    std::cerr << "note: " << path << ": " << input.read.polygons_triangulated << " polygons triangulated\n";
  }
  if (input.read.vertices_merged > 0 || input.read.faces_dropped > 0) {
    std::cerr << "note: " << path << ": welding merged " << input.read.vertices_merged << " vertices and dropped "
              << input.read.faces_dropped << " collapsed faces\n";
  }
  if (input.unreferenced_dropped > 0) {
    std::cerr << "note: " << path << ": " << input.unreferenced_dropped << " unreferenced vertices dropped\n";
  }
  if (input.repair && input.repair->collapses + input.repair->flips > 0) {
    std::cerr << "note: " << path << ": repair collapsed " << input.repair->collapses << " edges and flipped "
              << input.repair->flips << " (faces " << input.repair->faces_before << " -> " << input.repair->faces_after
              << ", the surface moved at most " << input.repair->max_distance << ")\n";
  }
}

}  // namespace

LoadedInput load_command_input(const std::string& path, const InputArguments& args, bool require_valid) {
  LoadOptions options;
  options.read.weld = args.weld;
  options.read.max_faces = args.max_faces;
  options.repair = args.repair;
  options.require_valid = require_valid;
  try {
    LoadedInput input = load_input(path, options);
    print_notes(path, input);
    return input;
  } catch (const InvalidMeshError& error) {
    throw InputError(error.where(), with_advice(error.problem(), args));
  }
}

}  // namespace mesh567::app
