#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/input_options.hpp"
#include "app/named_choice.hpp"
#include "app/progress_display.hpp"
#include "app/whole_number.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/write_mesh.hpp"
#include "core/mesh_stats.hpp"
#include "core/metrics/surface_distance.hpp"
#include "core/metrics/triangle_bvh.hpp"
#include "core/metrics/triangle_quality.hpp"
#include "core/remesh_options.hpp"
#include "optimized/remesh.hpp"
#include "reference/remesh.hpp"

namespace mesh567::app {
namespace {

struct RemeshArguments {
  std::string input;
  std::string output;
  std::string implementation = "optimized";
  std::optional<std::size_t> target_faces;
  bool no_decimate = false;
  bool no_enhance = false;
  bool no_length_pass = false;
  std::optional<Stage> stop_after;
  InputArguments input_options;
  bool force = false;
  bool quiet = false;
  std::string stats_json;
  RemeshOptions options;
};

//! Paths name the same file when they resolve to the same existing file, or are equal once made
//! absolute and normal (the output may not exist yet).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code error;
  if (std::filesystem::equivalent(a, b, error)) return true;
  return std::filesystem::absolute(a).lexically_normal() == std::filesystem::absolute(b).lexically_normal();
}

//! Fails before any work when an output's folder is missing or not a folder, so that a long run does not
//! end in an error that was knowable at the start. (Whether it is writable shows only when writing.)
void require_writable_folder(const std::filesystem::path& output) {
  const std::filesystem::path folder = output.parent_path().empty() ? "." : output.parent_path();
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(folder, error);
  if (!error && !std::filesystem::is_directory(status)) error = std::make_error_code(std::errc::not_a_directory);
  if (error) throw OutputError("cannot write " + output.string() + ": " + folder.string() + ": " + error.message());
}

//! The path and, when it is large enough to take a while, its size: "bunny.off (45.2 MB)".
std::string described(const std::string& path) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (error || bytes < 1'000'000) return path;
  char size[32];
  std::snprintf(size, sizeof size, " (%.1f MB)", static_cast<double>(bytes) / 1e6);
  return path + size;
}

//! The stage that runs after `finished`, if the options run one.
std::optional<Stage> next_stage(const std::string& finished, const RemeshOptions& options) {
  constexpr Stage order[] = {Stage::low_valence, Stage::subdivide, Stage::high_valence, Stage::decimate,
                             Stage::enhance};
  bool after = false;
  for (const Stage stage : order) {
    if (after) {
      if ((stage == Stage::decimate && !options.decimate) || (stage == Stage::enhance && !options.enhance)) continue;
      return stage;
    }
    after = finished == stage_name(stage);
    if (after && options.stop_after == stage) return std::nullopt;
  }
  return std::nullopt;
}

void run_remesh(RemeshArguments args) {
  if (same_file(args.input, args.output) && !args.force) {
    throw CLI::ValidationError("-o", "the output " + args.output + " is the input; pass --force to overwrite it");
  }
  if (!format_from_extension(args.output) || *format_from_extension(args.output) == MeshFormat::stl) {
    throw CLI::ValidationError("-o", "the output must end in .obj, .off or .ply: " + args.output);
  }
  require_writable_folder(args.output);
  if (!args.stats_json.empty()) require_writable_folder(args.stats_json);
  const auto start = std::chrono::steady_clock::now();

  ProgressDisplay display(!args.quiet && ProgressDisplay::stderr_is_terminal());
  display.begin("reading " + described(args.input));
  const LoadedInput input = load_command_input(args.input, args.input_options, true);
  display.idle();

  RemeshOptions options = args.options;
  options.target_faces = args.target_faces;
  options.decimate = !args.no_decimate;
  options.enhance = !args.no_enhance;
  options.equalise_lengths = !args.no_length_pass;
  options.stop_after = args.stop_after;
  if (!args.quiet) {
    options.on_stage = [&display, &options](const StageReport& stage) {
      char line[128];
      std::snprintf(line, sizeof line, "%-10s %9.3f s  %10zu vertices  %10zu faces\n", stage.name.c_str(),
                    stage.seconds, stage.vertices, stage.faces);
      display.print(line);
      const std::optional<Stage> next = next_stage(stage.name, options);
      // Enhancement reports at the end of each iteration; until the first, the line says which one runs.
      if (next == Stage::enhance) {
        display.begin("enhance    iteration 1 of " + std::to_string(options.iterations));
      } else if (next) {
        display.begin(stage_name(*next));
      } else {
        display.idle();
      }
    };
    options.on_progress = [&display](const ProgressUpdate& update) { display.update(update); };
  }
  // The pipeline analyses the input (features, surface stars) before its first stage starts.
  display.begin(std::string("analysing the input, then ") + stage_name(Stage::low_valence));
  // Both implementations produce the same mesh (the differential tests prove it); optimized is faster.
  const RemeshResult result = args.implementation == "reference" ? reference::remesh(input, options)
                                                                 : optimized::remesh(input, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  display.begin("measuring");
  // Each set of statistics sorts the mesh's face sides twice (seconds on million-face meshes): only what
  // is printed or written is measured.
  const std::optional<MeshStats> output_stats =
      args.quiet && args.stats_json.empty() ? std::nullopt : std::optional(compute_stats(result.mesh));
  if (!args.stats_json.empty()) {
    nlohmann::json json;
    json["input"] = to_json(compute_stats(input.soup));
    json["output"] = to_json(*output_stats);
    if (input.repair) json["repair"] = to_json(*input.repair);
    json["stages"] = nlohmann::json::array();
    for (const StageReport& stage : result.stages) {
      json["stages"].push_back(
          {{"name", stage.name}, {"seconds", stage.seconds}, {"vertices", stage.vertices}, {"faces", stage.faces}});
    }
    // Fidelity is measured only when asked for: on million-face meshes it costs seconds.
    json["hausdorff"] = metrics::to_json(metrics::surface_distance(input.soup, result.mesh));
    json["quality"] = metrics::to_json(metrics::triangle_quality(result.mesh, metrics::TriangleBvh(input.soup)));
    json["stop_reason"] = result.stop_reason;
    json["subdivided"] = result.subdivided;
    json["implementation"] = args.implementation;
    json["seconds"] = seconds;
    // The statistics go first and the mesh last: a failure on either leaves no new output behind.
    write_file_atomically(args.stats_json, json.dump(2) + "\n");
  }
  display.begin("writing " + args.output);
  try {
    write_mesh(args.output, result.mesh);
  } catch (...) {
    if (!args.stats_json.empty()) std::filesystem::remove(args.stats_json);
    throw;
  }
  display.idle();
  if (!args.quiet) {
    std::cout << to_text(*output_stats) << "stop reason: " << result.stop_reason << "\n";
  }
}

}  // namespace

void add_remesh_command(CLI::App& app) {
  auto args = std::make_shared<RemeshArguments>();
  CLI::App* command = app.add_subcommand("remesh", "Convert a closed triangle mesh into a 5-6-7 mesh");
  command->add_option("IN", args->input, "Input mesh (.obj .off .ply .stl)")->required();
  command->add_option("-o,--output", args->output, "Output mesh (.obj .off .ply)")->required();
  command->add_option("--impl", args->implementation, "Implementation")
      ->check(CLI::IsMember({"reference", "optimized"}))
      ->capture_default_str();
  command->add_option("--target-faces", args->target_faces, "Decimation target (default: the input's face count)")
      ->transform(whole_number("faces", "", 1, std::numeric_limits<std::uint64_t>::max()));
  command->add_flag("--no-decimate", args->no_decimate, "Skip decimation (faster, 9x the faces)");
  command->add_flag("--no-enhance", args->no_enhance, "Skip geometry enhancement");
  const std::vector<std::pair<std::string, Stage>> stages{{"low", Stage::low_valence},
                                                          {"subdivide", Stage::subdivide},
                                                          {"high", Stage::high_valence},
                                                          {"decimate", Stage::decimate}};
  command
      ->add_option("--stop-after", args->stop_after,
                   "Stop after this stage: low (low-valence removal), subdivide, high (high-valence removal), decimate")
      ->transform(named_choice(stages))
      ->type_name(choice_names(stages));
  command->add_option("--alpha", args->options.alpha, "High-valence relaxation weight α")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI::Option* flip_flatness =
      command
          ->add_option("--flip-flatness", args->options.flip_flatness,
                       "Minimum normal dot product for a flip: decimation's, and enhancement's unless "
                       "--enhance-flip-flatness is given")
          ->check(CLI::Range(-1.0, 1.0))
          ->capture_default_str();
  CLI::Option* enhance_flip_flatness =
      command
          ->add_option("--enhance-flip-flatness", args->options.enhance_flip_flatness,
                       "Minimum normal dot product for an enhancement flip")
          ->check(CLI::Range(-1.0, 1.0))
          ->capture_default_str();
  command->add_option("--feature-slide", args->options.feature_slide,
                      "How far off their merged quadric two feature vertices may merge along a crease (0: never)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--rigidity", args->options.rigidity, "Feature threshold r on face-normal dot products")
      ->check(CLI::Range(-1.0, 1.0))
      ->capture_default_str();
  command->add_option("--smooth-speed", args->options.smooth_speed, "Laplacian step s")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  command->add_option("--iterations", args->options.iterations, "Enhancement iterations")
      ->transform(whole_number("iterations", "", 0, std::numeric_limits<int>::max()))
      ->capture_default_str();
  command->add_flag("--no-length-pass", args->no_length_pass,
                    "Skip enhancement's length pass (collapses of short and splits of long edges): decimation's "
                    "vertices and face count are kept");
  command->add_option("--threads", args->options.threads,
                      "Threads for the parallel steps of --impl optimized (0: all cores); the output is the same")
      ->transform(whole_number("threads", " (0: all cores)"))
      ->capture_default_str();
  add_input_options(*command, args->input_options);
  command->add_flag("--force", args->force, "Allow the output to overwrite the input");
  command->add_flag("-q,--quiet", args->quiet, "Print nothing but errors");
  command->add_option("--stats-json", args->stats_json, "Write statistics of the run as JSON to this file");
  command->callback([args, flip_flatness, enhance_flip_flatness] {
    // --flip-flatness bounded the flips of both phases before enhancement had a bound of its own; a
    // script that sets it keeps that meaning.
    if (flip_flatness->count() > 0 && enhance_flip_flatness->count() == 0) {
      args->options.enhance_flip_flatness = args->options.flip_flatness;
    }
    run_remesh(*args);
  });
}

}  // namespace mesh567::app
