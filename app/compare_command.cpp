#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/input_options.hpp"
#include "app/whole_number.hpp"
#include "core/metrics/surface_distance.hpp"
#include "core/metrics/triangle_bvh.hpp"
#include "core/metrics/triangle_quality.hpp"

namespace mesh567::app {
namespace {

struct CompareArguments {
  std::string a;
  std::string b;
  bool json = false;
  InputArguments input_options;
  std::uint64_t samples = metrics::SamplingOptions{}.face_sample_budget;
  unsigned threads = 0;
};

std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(6) << value;
  return out.str();
}

std::string angle(double degrees) { return number(degrees) + " deg"; }

std::string percent(double share) { return number(100.0 * share) + " %"; }

void row(std::ostream& out, const std::string& label, const std::string& value) {
  out << "  " << std::left << std::setw(24) << label << value << '\n';
}

std::string to_text(const metrics::SurfaceDistance& d, const metrics::TriangleQuality& q) {
  std::ostringstream out;
  out << "distance\n";
  row(out, "forward (A to B)", number(d.forward));
  row(out, "backward (B to A)", number(d.backward));
  row(out, "symmetric (Hausdorff)", number(d.symmetric));
  row(out, "relative (/ diagonal A)", number(d.relative));
  row(out, "mean", number(d.mean));
  row(out, "rms", number(d.rms));
  row(out, "samples A / B", std::to_string(d.forward_samples) + " / " + std::to_string(d.backward_samples));
  out << "quality of B (inverted relative to A)\n";
  row(out, "faces", std::to_string(q.faces));
  row(out, "min angle", angle(q.min_angle_deg));
  row(out, "mean min angle", angle(q.mean_min_angle_deg));
  row(out, "min angle below 10 deg", percent(q.share_below_10deg));
  row(out, "min angle below 20 deg", percent(q.share_below_20deg));
  row(out, "max aspect ratio", number(q.max_aspect_ratio));
  row(out, "mean aspect ratio", number(q.mean_aspect_ratio));
  row(out, "inverted faces", std::to_string(q.inverted_faces.value_or(0)));
  return out.str();
}

void run_compare(const CompareArguments& args) {
  // Either may be any mesh that reads: distances are defined between soups.
  const TriangleSoup a = load_command_input(args.a, args.input_options, false).soup;
  const TriangleSoup b = load_command_input(args.b, args.input_options, false).soup;
  metrics::SurfaceDistanceOptions options;
  options.sampling.face_sample_budget = args.samples;
  options.threads = args.threads;
  const metrics::SurfaceDistance distance = metrics::surface_distance(a, b, options);
  const metrics::TriangleQuality quality = metrics::triangle_quality(b, metrics::TriangleBvh(a));
  if (args.json) {
    const nlohmann::json report = {{"hausdorff", to_json(distance)}, {"quality", to_json(quality)}};
    std::cout << report.dump(2) << '\n';
  } else {
    std::cout << to_text(distance, quality);
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArguments>();
  CLI::App* command = app.add_subcommand(
      "compare", "Print the surface distance between meshes A and B, and B's triangle quality relative to A");
  command->add_option("A", args->a, "Reference mesh (.obj .off .ply .stl)")->required();
  command->add_option("B", args->b, "Mesh to compare against it")->required();
  command->add_flag("--json", args->json, R"(Print {"hausdorff": {...}, "quality": {...}} as JSON)");
  add_input_options(*command, args->input_options);
  command->add_option("--samples", args->samples, "Face samples spread over each surface, by area")
      ->transform(whole_number("samples", "", 0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  command->add_option("--threads", args->threads, "Threads for the distance queries (0: all cores)")
      ->transform(whole_number("threads", " (0: all cores)"))
      ->capture_default_str();
  command->callback([args] { run_compare(*args); });
}

}  // namespace mesh567::app
