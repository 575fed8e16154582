#include <iostream>
#include <string>

#include "app/commands.hpp"
#include "core/feature_vertices.hpp"
#include "core/input_error.hpp"
#include "core/io/read_mesh.hpp"
#include "core/io/write_mesh.hpp"
#include "core/validate.hpp"

namespace mesh567::app {
namespace {

// Held feature vertices in red, the rest in light grey: the paper's interactive threshold preview as a file.
constexpr Rgb kFeatureColour{220, 40, 30};
constexpr Rgb kPlainColour{200, 200, 200};

struct FeaturesArguments {
  std::string input;
  std::string output;
  double rigidity = 0.15;
  bool weld = false;
};

void run_features(const FeaturesArguments& args) {
  ReadOptions read_options;
  read_options.weld = args.weld;
  ReadReport report = read_mesh(args.input, read_options);
  drop_unreferenced_vertices(report.soup);
  const ValidationReport validation = validate(report.soup);
  if (!validation.valid) throw InputError({args.input, std::nullopt, std::nullopt}, validation.problems.front());

  const std::vector<bool> features = feature_vertices(report.soup, args.rigidity);
  TriangleSoup coloured = report.soup;
  coloured.colors.resize(coloured.positions.size());
  std::size_t count = 0;
  for (std::size_t v = 0; v < features.size(); ++v) {
    coloured.colors[v] = features[v] ? kFeatureColour : kPlainColour;
    count += features[v] ? 1u : 0u;
  }
  write_mesh(args.output, coloured);
  std::cout << count << " of " << features.size() << " vertices are features at rigidity " << args.rigidity << '\n';
}

}  // namespace

void add_features_command(CLI::App& app) {
  auto args = std::make_shared<FeaturesArguments>();
  CLI::App* command = app.add_subcommand(
      "features", "Write the input with the feature vertices that enhancement holds fixed coloured red");
  command->add_option("IN", args->input, "Input mesh (.obj .off .ply .stl)")->required();
  command->add_option("-o,--output", args->output, "Coloured output (.ply, .off or .obj)")->required();
  command->add_option("--rigidity", args->rigidity, "Feature threshold r on face-normal dot products")
      ->check(CLI::Range(-1.0, 1.0))
      ->capture_default_str();
  command->add_flag("--weld", args->weld, "Merge exactly coincident vertices of indexed formats first");
  command->callback([args] { run_features(*args); });
}

}  // namespace mesh567::app
