// libFuzzer target: the whole reference pipeline on any closed mesh an OBJ file can hold, checking the
// theorem it promises. The input is OBJ text followed by kOptionBytes bytes that choose the options, so
// that every run replays exactly; the last option byte's bit 7 asks for repair (--repair) first. A mesh
// that does not read, is not valid (after repair, when asked) or has more than kMaxFaces faces is skipped;
// on one that is, a broken promise traps:
//  - repair (when it did something) changed the components or genera, or put a vertex where no vertex of
//    the mesh as read was (ALGORITHM.md, appendix R);
//  - reference::remesh throws std::invalid_argument (validate_input() accepted its input);
//  - the output is not valid (validate), or its valences are not >= 5 after low-valence removal and in
//    5..7 after high-valence removal and every later stage;
//  - the number of components, their genera or the Euler characteristic changed;
//  - decimation added faces or removed an odd number, or its stop reason disagrees with the target
//    (target_reached with more faces than the target, no_flip_possible with at most as many);
//  - enhancement changed the face count without the length pass, or with it by an odd number or out of
//    the band [floor(0.99 F), floor(1.04 F)] around the F faces it started from (ALGORITHM.md §5.5.0);
//  - the stop reason, the stage reports or the final face count disagree with the options;
//  - an output vertex is farther than 1e-9 of the diagonal from the input surface (ALGORITHM.md §5.6:
//    every stage keeps every vertex on it; checked by brute force, on inputs of up to kMaxCheckedFaces);
//  - two runs on the same input and options differ (checked for inputs that ask for it).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "core/mesh_stats.hpp"
#include "core/remesh_options.hpp"
#include "core/same_bits.hpp"
#include "core/validate.hpp"
#include "fuzz/pipeline_case.hpp"
#include "reference/remesh.hpp"
#include "verify/support/surface_distance.hpp"

namespace {

using mesh567::RemeshOptions;
using mesh567::Stage;
using mesh567::TriangleSoup;

using mesh567::fuzz::kOptionBytes;
//! Test mode checks every invariant after every mutation, O(E) each, and the surface check is O(V * F):
//! only on small meshes.
constexpr std::size_t kMaxCheckedFaces = 300;

void require(bool condition) {
  if (!condition) {
    __builtin_trap();
  }
}

//! Byte 0: target faces as a multiple (in 64ths) of the input's, 255 for none. Byte 1: bit 0 decimate,
//! bit 1 enhance, bit 2 stop after stage (byte 1 >> 3) % 5, bit 6 check invariants, bit 7 run twice.
//! Bytes 2 to 6: alpha, flip_flatness (both phases'), rigidity, smooth_speed, iterations 0 to 3 (byte 6's
//! bits 0 and 1; its bit 2 turns enhancement's length pass off, so that the seeds, which leave it clear,
//! keep the default; its bit 7 is kRepairBit, read by pipeline_case).
struct Choice {
  RemeshOptions options;
  bool run_twice = false;
};

Choice choose(const std::array<std::uint8_t, kOptionBytes>& b, std::size_t input_faces) {
  Choice choice;
  RemeshOptions& o = choice.options;
  if (b[0] != 255) {
    o.target_faces = input_faces * b[0] / 64;
  }
  o.decimate = (b[1] & 1U) != 0;
  o.enhance = (b[1] & 2U) != 0;
  if ((b[1] & 4U) != 0) {
    o.stop_after = static_cast<Stage>((b[1] >> 3U) % 5U);
  }
  o.check_invariants = (b[1] & 64U) != 0 && input_faces <= kMaxCheckedFaces;
  choice.run_twice = (b[1] & 128U) != 0;
  o.alpha = 0.25 * (1.0 + b[2]);
  o.flip_flatness = -1.0 + 2.0 * b[3] / 255.0;
  o.enhance_flip_flatness = o.flip_flatness;
  o.rigidity = -1.0 + 2.0 * b[4] / 255.0;
  o.smooth_speed = b[5] / 255.0;
  o.iterations = b[6] % 4;
  o.equalise_lengths = (b[6] & 4U) == 0;
  return choice;
}

std::vector<long> sorted_genera(const mesh567::MeshStats& stats) {
  std::vector<long> genera = stats.genus_per_component;
  std::sort(genera.begin(), genera.end());
  return genera;
}

//! The stages remesh runs for these options, in order.
std::vector<Stage> expected_stages(const RemeshOptions& o) {
  std::vector<Stage> stages;
  for (const Stage stage : {Stage::low_valence, Stage::subdivide, Stage::high_valence, Stage::decimate, Stage::enhance}) {
    if ((stage == Stage::decimate && !o.decimate) || (stage == Stage::enhance && !o.enhance)) {
      if (stage == Stage::decimate && o.stop_after == Stage::decimate) break;
      continue;
    }
    stages.push_back(stage);
    if (o.stop_after == stage) break;
  }
  return stages;
}

void check(const TriangleSoup& input, const mesh567::MeshStats& before, const RemeshOptions& o,
           const mesh567::RemeshResult& result) {
  const std::vector<Stage> stages = expected_stages(o);
  require(result.stages.size() == stages.size());
  for (std::size_t i = 0; i < stages.size(); ++i) {
    require(result.stages[i].name == mesh567::stage_name(stages[i]));
  }
  const Stage last = stages.back();
  require(result.stages.back().faces == result.mesh.triangles.size());

  require(mesh567::validate(result.mesh).valid);
  const mesh567::MeshStats after = mesh567::compute_stats(result.mesh);
  require(after.valid);
  require(after.min_valence >= 5);
  if (last != Stage::low_valence && last != Stage::subdivide) {
    require(after.max_valence <= 7);
  }
  require(after.components == before.components);
  require(after.euler_characteristic == before.euler_characteristic);
  require(sorted_genera(after) == sorted_genera(before));
  if (input.triangles.size() <= kMaxCheckedFaces) {
    require(mesh567::verify::positions_off_surface(result.mesh, input).empty());
  }

  const std::size_t target = o.target_faces.value_or(input.triangles.size());
  const bool decimated = std::find(stages.begin(), stages.end(), Stage::decimate) != stages.end();
  if (decimated) {
    const std::size_t at = static_cast<std::size_t>(std::find(stages.begin(), stages.end(), Stage::decimate) - stages.begin());
    const std::size_t faces_before = result.stages[at - 1].faces;
    const std::size_t faces_after = result.stages[at].faces;
    require(faces_after <= faces_before);
    require((faces_before - faces_after) % 2 == 0);
    if (result.stop_reason == "target_reached") {
      require(faces_after <= target);
    } else {
      require(result.stop_reason == "no_flip_possible");
      require(faces_after > target);
    }
  } else if (o.stop_after == last && last != Stage::enhance) {
    require(result.stop_reason == std::string("stopped_after_") + mesh567::stage_name(last));
  } else {
    require(!o.decimate && result.stop_reason == "decimation_disabled");
  }
}

//! Enhancement keeps the face count, or with the length pass changes it by collapses and splits of two
//! faces each within [floor(0.99 F), floor(1.04 F)], F the faces it starts from (the products in doubles).
void check_enhancement_faces(const RemeshOptions& o, const mesh567::RemeshResult& result) {
  const auto enhanced = std::find_if(result.stages.begin(), result.stages.end(), [](const mesh567::StageReport& s) {
    return s.name == mesh567::stage_name(Stage::enhance);
  });
  if (enhanced == result.stages.end()) return;
  const std::size_t before = (enhanced - 1)->faces;
  const std::size_t after = enhanced->faces;
  if (!o.equalise_lengths) {
    require(after == before);
    return;
  }
  require(after % 2 == before % 2);
  require(after >= static_cast<std::size_t>(std::floor(0.99 * static_cast<double>(before))));
  require(after <= static_cast<std::size_t>(std::floor(1.04 * static_cast<double>(before))));
}

void check_repair(const TriangleSoup& read, const TriangleSoup& repaired, const mesh567::MeshStats& after) {
  const mesh567::MeshStats before = mesh567::compute_stats(read);
  require(after.components == before.components);
  require(sorted_genera(after) == sorted_genera(before));
  std::vector<mesh567::Vec3> positions = read.positions;
  const auto less = [](const mesh567::Vec3& a, const mesh567::Vec3& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  };
  std::sort(positions.begin(), positions.end(), less);
  for (const mesh567::Vec3& p : repaired.positions) {
    require(std::binary_search(positions.begin(), positions.end(), p, less));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::optional<mesh567::fuzz::PipelineCase> parsed = mesh567::fuzz::pipeline_case(data, size);
  if (!parsed) {
    return 0;
  }
  const TriangleSoup& input = parsed->input;
  const std::array<std::uint8_t, kOptionBytes>& option_bytes = parsed->option_bytes;
  const mesh567::MeshStats before = mesh567::compute_stats(input);
  if (parsed->unrepaired) {
    check_repair(*parsed->unrepaired, input, before);
  }
  const Choice choice = choose(option_bytes, input.triangles.size());

  mesh567::RemeshResult result;
  try {
    result = mesh567::reference::remesh(input, choice.options);
  } catch (const std::invalid_argument&) {
    require(false);
  }
  check(input, before, choice.options, result);
  check_enhancement_faces(choice.options, result);
  if (choice.run_twice) {
    require(same_bits(mesh567::reference::remesh(input, choice.options).mesh, result.mesh));
  }
  return 0;
}
