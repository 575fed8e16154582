#include <algorithm>
#include <cstdint>
#include <limits>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "app/commands.hpp"
#include "app/input_options.hpp"
#include "app/whole_number.hpp"
#include "core/io/read_mesh.hpp"
#include "core/mesh_stats.hpp"
#include "core/metrics/surface_distance.hpp"
#include "core/validate.hpp"
#include "core/vertex_valences.hpp"

namespace mesh567::app {
namespace {

struct CheckArguments {
  std::string input;
  std::string output;
  InputArguments input_options;
  double max_hausdorff = 0.01;
  bool json = false;
  std::uint64_t samples = metrics::SamplingOptions{}.face_sample_budget;
};

struct Condition {
  std::string name;
  bool passed = false;
  std::string detail;
};

std::string list(std::vector<long> values) {
  std::sort(values.begin(), values.end());
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i == 0 ? "" : ", ") + std::to_string(values[i]);
  return text + "]";
}

//! The first vertex (by index) whose valence (distinct neighbours) is outside 5..7, and how many there are.
Condition valences_567(const TriangleSoup& soup) {
  const std::vector<int> valence = vertex_valences(soup);
  std::size_t outside = 0;
  std::size_t first = 0;
  for (std::size_t v = valence.size(); v-- > 0;) {
    if (valence[v] < 5 || valence[v] > 7) {
      ++outside;
      first = v;
    }
  }
  if (outside == 0) return {"valence_567", true, "every vertex has valence 5, 6 or 7"};
  return {"valence_567", false,
          "vertex " + std::to_string(first) + " has valence " + std::to_string(valence[first]) +
              (outside > 1 ? " (" + std::to_string(outside - 1) + " more outside 5-7)" : "")};
}

std::vector<Condition> conditions(const TriangleSoup& in, const TriangleSoup& out, const CheckArguments& args,
                                  metrics::SurfaceDistance& distance) {
  const double max_hausdorff = args.max_hausdorff;
  std::vector<Condition> result;
  const ValidationReport validation = validate(out);
  std::string problems;
  for (const std::string& p : validation.problems) problems += (problems.empty() ? "" : "; ") + p;
  result.push_back({"valid", validation.valid,
                    validation.valid ? "a closed, consistently oriented, simplicial 2-manifold" : problems});
  result.push_back(valences_567(out));
  const MeshStats in_stats = compute_stats(in);
  const MeshStats out_stats = compute_stats(out);
  std::vector<long> in_genus = in_stats.genus_per_component;
  std::vector<long> out_genus = out_stats.genus_per_component;
  std::sort(in_genus.begin(), in_genus.end());
  std::sort(out_genus.begin(), out_genus.end());
  const bool same_genus = validation.valid && in_genus == out_genus;
  result.push_back({"genus", same_genus,
                    (validation.valid ? "" : "OUT is not a closed manifold; ") + std::string("genus per component ") +
                        list(out_genus) + ", IN's " + list(in_genus)});
  metrics::SurfaceDistanceOptions options;
  options.sampling.face_sample_budget = args.samples;
  distance = metrics::surface_distance(in, out, options);
  std::ostringstream detail;
  detail << "relative Hausdorff distance " << distance.relative << (distance.relative <= max_hausdorff ? " <= " : " > ")
         << max_hausdorff;
  if (distance.relative > max_hausdorff) {
    const bool forward = distance.forward >= distance.backward;
    const Vec3 at = forward ? distance.forward_at : distance.backward_at;
    detail << ", farthest at (" << at.x << ", " << at.y << ", " << at.z << ") on " << (forward ? "IN" : "OUT");
  }
  result.push_back({"hausdorff", distance.relative <= max_hausdorff, detail.str()});
  return result;
}

void run_check(const CheckArguments& args) {
  const LoadedInput in = load_command_input(args.input, args.input_options, true);
  // OUT is checked as it is in its file: no welding, no repair, unreferenced vertices count against it.
  const ReadReport out = read_mesh(args.output);
  metrics::SurfaceDistance distance;
  const std::vector<Condition> checked = conditions(in.soup, out.soup, args, distance);
  const bool passed = std::all_of(checked.begin(), checked.end(), [](const Condition& c) { return c.passed; });
  if (args.json) {
    nlohmann::json json;
    json["passed"] = passed;
    json["conditions"] = nlohmann::json::array();
    for (const Condition& c : checked)
      json["conditions"].push_back({{"name", c.name}, {"passed", c.passed}, {"detail", c.detail}});
    json["hausdorff"] = metrics::to_json(distance);
    json["max_hausdorff"] = args.max_hausdorff;
    std::cout << json.dump(2) << '\n';
  } else {
    for (const Condition& c : checked)
      std::cout << (c.passed ? "ok     " : "FAILED ") << c.name << ": " << c.detail << '\n';
    std::cout << (passed ? "passed" : "failed") << '\n';
  }
  if (!passed) throw ConditionsFailed();
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto args = std::make_shared<CheckArguments>();
  CLI::App* command = app.add_subcommand(
      "check",
      "Exit 0 when OUT is a 5-6-7 remeshing of IN: a closed manifold, every valence 5-7, IN's genus per component, "
      "within --max-hausdorff of IN; else 1, naming each failed condition");
  command->add_option("IN", args->input, "The original mesh (.obj .off .ply .stl); --weld, --repair apply to it")
      ->required();
  command->add_option("OUT", args->output, "The remeshed mesh to check")->required();
  command
      ->add_option("--max-hausdorff", args->max_hausdorff,
                   "Largest allowed symmetric Hausdorff distance, relative to IN's bounding-box diagonal")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--samples", args->samples, "Face samples spread over each surface, by area")
      ->transform(whole_number("samples", "", 0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  command->add_flag("--json", args->json, R"(Print {"passed", "conditions": [{name, passed, detail}], "hausdorff"})");
  command->callback([args] { run_check(*args); });
}

}  // namespace mesh567::app
