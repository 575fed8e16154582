#include <iostream>
#include <string>

#include "app/commands.hpp"
#include "app/input_options.hpp"
#include "core/crease_vertices.hpp"
#include "core/feature_vertices.hpp"
#include "core/io/write_mesh.hpp"

namespace mesh567::app {
namespace {

// The paper's interactive threshold preview as a file: the feature vertices enhancement holds fixed in
// red, those that slide along their crease (ALGORITHM.md §5.2) in orange, the tips it moves within their
// reach in yellow, the rest in light grey.
constexpr Rgb kFixedColour{220, 40, 30};
constexpr Rgb kSlidingColour{245, 150, 30};
constexpr Rgb kTipColour{240, 210, 40};
constexpr Rgb kPlainColour{200, 200, 200};

struct FeaturesArguments {
  std::string input;
  std::string output;
  double rigidity = 0.15;
  InputArguments input_options;
};

void run_features(const FeaturesArguments& args) {
  const LoadedInput input = load_command_input(args.input, args.input_options, true);
  const std::vector<bool> features = feature_vertices(input.soup, args.rigidity);
  const CreaseAnalysis creases = crease_analysis(input.soup, args.rigidity, features);
  TriangleSoup coloured = input.soup;
  coloured.colors.resize(coloured.positions.size());
  std::size_t count = 0;
  std::size_t sliding = 0;
  std::size_t tips = 0;
  for (std::size_t v = 0; v < features.size(); ++v) {
    const bool slides = features[v] && creases.creases[v].has_value();
    const bool tip = creases.tips[v];
    coloured.colors[v] = slides ? kSlidingColour : tip ? kTipColour : features[v] ? kFixedColour : kPlainColour;
    count += features[v] ? 1u : 0u;
    sliding += slides ? 1u : 0u;
    tips += tip ? 1u : 0u;
  }
  write_mesh(args.output, coloured);
  std::cout << count << " of " << features.size() << " vertices are features at rigidity " << args.rigidity << '\n'
            << sliding << " of them slide along a crease (orange), " << count - sliding - tips
            << " are held fixed (red)\n"
            << tips << " are tips, moved within a quarter edge of their input position (yellow)\n";
}

}  // namespace

void add_features_command(CLI::App& app) {
  auto args = std::make_shared<FeaturesArguments>();
  CLI::App* command = app.add_subcommand(
      "features", "Write the input with its feature vertices coloured: red where enhancement holds them fixed, orange where they slide along a crease, yellow for tips it moves within a quarter edge of where they are");
  command->add_option("IN", args->input, "Input mesh (.obj .off .ply .stl)")->required();
  command->add_option("-o,--output", args->output, "Coloured output (.ply, .off or .obj)")->required();
  command->add_option("--rigidity", args->rigidity, "Feature threshold r on face-normal dot products")
      ->check(CLI::Range(-1.0, 1.0))
      ->capture_default_str();
  add_input_options(*command, args->input_options);
  command->callback([args] { run_features(*args); });
}

}  // namespace mesh567::app
