#include <cstdint>
#include <limits>
#include <utility>
#include <vector>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "app/named_choice.hpp"
#include "app/whole_number.hpp"
#include "core/generate/generate_mesh.hpp"
#include "core/io/mesh_format.hpp"
#include "core/io/write_mesh.hpp"

namespace mesh567::app {
namespace {

struct GenerateArguments {
  std::string output;
  generate::GenerateOptions options;
};

void run_generate(const GenerateArguments& args) {
  if (!format_from_extension(args.output) || *format_from_extension(args.output) == MeshFormat::stl) {
    throw CLI::ValidationError("-o", "the output must end in .obj, .off or .ply: " + args.output);
  }
  write_mesh(args.output, generate::generate_mesh(args.options));
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArguments>();
  CLI::App* command = app.add_subcommand(
      "generate", "Write a closed mesh from the property tests' generators (valid by construction, one per seed)");
  command->add_option("-o,--output", args->output, "Output mesh (.obj .off .ply)")->required();
  command->add_option("--genus", args->options.genus, "Genus (random, low-cluster, high-cluster; components: at most)")
      ->transform(whole_number("holes", "", 0, 1000))
      ->capture_default_str();
  command
      ->add_option("--faces", args->options.faces,
                   "About this many faces (the nearest resolution of the base surface; solids ignore it)")
      ->transform(whole_number("faces", "", 1, 100'000'000))
      ->capture_default_str();
  std::vector<std::pair<std::string, generate::Family>> families;
  for (const generate::Family f :
       {generate::Family::random, generate::Family::tetrahedron, generate::Family::octahedron,
        generate::Family::icosahedron, generate::Family::bipyramid, generate::Family::low_cluster,
        generate::Family::high_cluster, generate::Family::components}) {
    families.emplace_back(generate::family_name(f), f);
  }
  command
      ->add_option("--family", args->options.family,
                   "random: a base surface of the genus with random legal edits; tetrahedron, octahedron, "
                   "icosahedron; bipyramid (apex valence faces/2); low-cluster / high-cluster: adjacent valence-3 "
                   "and -4 vertices / high-valence vertices close together; components: 2 or 3 side by side")
      ->transform(named_choice(families))
      ->type_name(choice_names(families))
      ->default_str("random");
  command->add_option("--seed", args->options.seed, "Seed of the random edits (the same seed, the same mesh)")
      ->transform(whole_number("seed", "", 0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  command->callback([args] { run_generate(*args); });
}

}  // namespace mesh567::app
