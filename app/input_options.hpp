#pragma once
// The options of every command that reads a mesh (--weld, --repair, --max-faces) and what the command
// line adds to the library's input contract (core/input/load_input.hpp): advice that names its options,
// notes on stderr, the repair's JSON. A command takes them in two lines: add_input_options when it is
// set up, load_command_input when it runs.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/input/load_input.hpp"
#include "core/validate.hpp"

namespace mesh567::app {

struct InputArguments {
  bool weld = false;
  bool repair = false;
  std::uint64_t max_faces = ReadOptions{}.max_faces;
};

//! Adds --weld, --repair and --max-faces to `command`, storing into `args`.
void add_input_options(CLI::App& command, InputArguments& args);

//! load_input with the arguments' options. An invalid mesh (when `require_valid`) is an InputError whose
//! message is the first problem's with_advice(). Notes (polygons split, welding, dropped vertices,
//! repair) go to stderr.
LoadedInput load_command_input(const std::string& path, const InputArguments& args, bool require_valid);

//! The problem's message, ending in the option that fixes it when there is one and `args` lack it:
//! ": try --weld" for a boundary where coincident positions exist, ": try --repair" for flat and too-thin
//! faces.
std::string with_advice(const Problem& problem, const InputArguments& args);

//! {collapses, flips, faces_before, faces_after, max_distance}: the stats JSON's `repair` object.
nlohmann::json to_json(const RepairReport& report);

}  // namespace mesh567::app
