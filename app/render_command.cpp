#include <array>
#include <utility>
#include <vector>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "app/input_options.hpp"
#include "app/named_choice.hpp"
#include "core/io/output_error.hpp"
#include "core/render/render_mesh.hpp"
#include "core/render/write_png.hpp"

namespace mesh567::app {
namespace {

struct RenderArguments {
  std::string input;
  std::string output;
  render::ColourScheme colours = render::ColourScheme::valence;
  std::array<double, 2> view{render::View{}.azimuth_deg, render::View{}.elevation_deg};
  std::array<int, 2> size{render::RenderOptions{}.width, render::RenderOptions{}.height};
  bool edges = false;
  double rigidity = render::PictureOptions{}.rigidity;
  InputArguments input_options;
};

void run_render(const RenderArguments& args) {
  if (std::filesystem::path(args.output).extension() != ".png") {
    throw CLI::ValidationError("-o", "the output must end in .png: " + args.output);
  }
  // Any mesh that reads is drawn, valid or not: a picture is a way to see what is wrong.
  const LoadedInput input = load_command_input(args.input, args.input_options, false);
  render::PictureOptions options;
  options.colours = args.colours;
  options.rigidity = args.rigidity;
  options.render.view = {args.view[0], args.view[1]};
  options.render.width = args.size[0];
  options.render.height = args.size[1];
  options.render.edges = args.edges;
  render::write_png(args.output, render::render_mesh(input.soup, options));
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArguments>();
  CLI::App* command = app.add_subcommand("render", "Draw the mesh into a PNG picture (software rasteriser)");
  command->add_option("IN", args->input, "Input mesh (.obj .off .ply .stl)")->required();
  command->add_option("-o,--output", args->output, "Output picture (.png)")->required();
  const std::vector<std::pair<std::string, render::ColourScheme>> schemes{
      {"valence", render::ColourScheme::valence},
      {"features", render::ColourScheme::features},
      {"quality", render::ColourScheme::quality},
      {"none", render::ColourScheme::none}};
  command
      ->add_option("--color", args->colours,
                   "valence (default): vertices of valence <=4 magenta, 5 blue, 6 light grey, 7 orange, >=8 red, "
                   "with a legend; features: the feature vertices (at --rigidity) that enhancement holds fixed red, those that slide along a crease orange, the tips it moves within a quarter edge yellow; "
                   "quality: faces by smallest angle, red 0 deg, yellow 30, green 60; none: plain grey")
      ->transform(named_choice(schemes))
      ->type_name(choice_names(schemes));
  command->add_option("--view", args->view, "Azimuth about the vertical (y) axis and elevation, in degrees")
      ->type_name("AZIMUTH ELEVATION")
      ->capture_default_str();
  command->add_option("--size", args->size, "Picture width and height in pixels")
      ->check(CLI::Range(1, 16384))
      ->type_name("W H")
      ->capture_default_str();
  command->add_flag("--edges", args->edges, "Draw the faces' edges");
  command->add_option("--rigidity", args->rigidity, "Feature threshold r for --color features")
      ->check(CLI::Range(-1.0, 1.0))
      ->capture_default_str();
  add_input_options(*command, args->input_options);
  command->callback([args] { run_render(*args); });
}

}  // namespace mesh567::app
