// libFuzzer target: reference::remesh and optimized::remesh on the same closed mesh and options must give
// the same output, bit for bit, after every stage and for the whole pipeline. The random tests draw meshes
// from generators; this lets libFuzzer steer towards the inputs (slivers, huge or tiny coordinates, many
// components, decimation ties) where the two implementations' floating-point or ordering could part ways.
// The input is OBJ text followed by kOptionBytes bytes that choose the options, laid out as fuzz_remesh's
// so that its seeds carry over. A mesh that does not read, is not valid or has more than kMaxFaces faces
// is skipped; on one that is, the pipeline runs five times on each side, stopping after low-valence
// removal, subdivision, high-valence removal, decimation and not at all, and each run traps unless (the
// reference runs on one thread, so this also checks that the optimized side's thread count, chosen by
// the input, changes nothing):
//  - neither side throws std::invalid_argument (validate_input() accepted the input);
//  - both return, or both throw an exception of the same dynamic type;
//  - both outputs have the same positions bit for bit in the same order (so -0.0 and 0.0 differ), the same
//    triangles in the same order (both list faces sorted), the same colours, stop reason, subdivided flag,
//    and the same stage names with the same vertex and face counts (timings aside).
// A failed check names the stage and what differs on stderr before the trap, to start the diagnosis.
#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>
#include <typeindex>
#include <typeinfo>
#include <variant>

#include "core/remesh_options.hpp"
#include "fuzz/pipeline_case.hpp"
#include "optimized/remesh.hpp"
#include "reference/remesh.hpp"

namespace {

using mesh567::RemeshOptions;
using mesh567::RemeshResult;
using mesh567::Stage;
using mesh567::TriangleSoup;

using mesh567::fuzz::kOptionBytes;
//! Test mode checks every invariant after every decimation step, O(E) each: only on small inputs, and
//! only when the mesh decimation starts from is small too (conversion can multiply faces by 80: an input
//! of 12 faces can reach decimation with 1,000 and spend seconds there under the sanitizers).
constexpr std::size_t kMaxCheckedFaces = 300;
constexpr std::size_t kMaxCheckedDecimationFaces = 600;

void require(bool condition, const char* stage, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz_differential: stop_after=%s: different %s\n", stage, what);
    __builtin_trap();
  }
}

//! Byte 0: target faces as a multiple (in 64ths) of the input's, 255 for none. Byte 1: bit 0 decimate,
//! bit 1 enhance, bits 3 and 4 threads (1 to 4; never 0, whose meaning depends on the machine and would
//! not replay), bit 6 test mode (see kMaxCheckedFaces); the other bits mean nothing here (fuzz_remesh's
//! stop stage and second run). Bytes 2 to 6: alpha, flip_flatness (both phases'), rigidity, smooth_speed,
//! iterations 0 to 3 (byte 6's bits 0 and 1; its bit 2 turns enhancement's length pass off, as in
//! fuzz_remesh, so that both its collapses and splits and the enhancement without them are compared).
RemeshOptions choose(const std::array<std::uint8_t, kOptionBytes>& b, std::size_t input_faces) {
  RemeshOptions o;
  if (b[0] != 255) {
    o.target_faces = input_faces * b[0] / 64;
  }
  o.decimate = (b[1] & 1U) != 0;
  o.enhance = (b[1] & 2U) != 0;
  o.threads = 1U + ((b[1] >> 3U) & 3U);
  o.check_invariants = (b[1] & 64U) != 0 && input_faces <= kMaxCheckedFaces;
  o.alpha = 0.25 * (1.0 + b[2]);
  o.flip_flatness = -1.0 + 2.0 * b[3] / 255.0;
  o.enhance_flip_flatness = o.flip_flatness;
  o.rigidity = -1.0 + 2.0 * b[4] / 255.0;
  o.smooth_speed = b[5] / 255.0;
  o.iterations = b[6] % 4;
  o.equalise_lengths = (b[6] & 4U) == 0;
  return o;
}

//! What one implementation made of the input: its result, or the dynamic type of the exception it threw.
using Outcome = std::variant<RemeshResult, std::type_index>;

Outcome run(const char* side, RemeshResult (*remesh)(const TriangleSoup&, const RemeshOptions&),
            const TriangleSoup& input, const RemeshOptions& options) {
  try {
    return remesh(input, options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fuzz_differential: %s throws std::invalid_argument on a valid input: %s\n", side, e.what());
    __builtin_trap();
  } catch (const std::exception& e) {
    return std::type_index(typeid(e));
  }
}

bool same_positions(const TriangleSoup& a, const TriangleSoup& b) {
  return std::equal(a.positions.begin(), a.positions.end(), b.positions.begin(), b.positions.end(),
                    [](const mesh567::Vec3& p, const mesh567::Vec3& q) {
                      return std::bit_cast<std::uint64_t>(p.x) == std::bit_cast<std::uint64_t>(q.x) &&
                             std::bit_cast<std::uint64_t>(p.y) == std::bit_cast<std::uint64_t>(q.y) &&
                             std::bit_cast<std::uint64_t>(p.z) == std::bit_cast<std::uint64_t>(q.z);
                    });
}

bool same_stages(const RemeshResult& a, const RemeshResult& b) {
  return std::equal(a.stages.begin(), a.stages.end(), b.stages.begin(), b.stages.end(),
                    [](const mesh567::StageReport& s, const mesh567::StageReport& t) {
                      return s.name == t.name && s.vertices == t.vertices && s.faces == t.faces;
                    });
}

void compare(const Outcome& ref, const Outcome& opt, const char* stage) {
  const auto* r = std::get_if<RemeshResult>(&ref);
  const auto* o = std::get_if<RemeshResult>(&opt);
  require((r == nullptr) == (o == nullptr), stage, "outcomes (only one side throws)");
  if (r == nullptr) {
    require(std::get<std::type_index>(ref) == std::get<std::type_index>(opt), stage, "exception types");
    return;
  }
  require(same_stages(*r, *o), stage, "stage reports");
  require(r->mesh.positions.size() == o->mesh.positions.size(), stage, "vertex counts");
  require(same_positions(r->mesh, o->mesh), stage, "positions");
  require(r->mesh.triangles == o->mesh.triangles, stage, "triangle lists");
  require(r->mesh.colors == o->mesh.colors, stage, "colours");
  require(r->stop_reason == o->stop_reason, stage, "stop reasons");
  require(r->subdivided == o->subdivided, stage, "subdivided flags");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::optional<mesh567::fuzz::PipelineCase> parsed = mesh567::fuzz::pipeline_case(data, size);
  if (!parsed) {
    return 0;
  }
  const TriangleSoup& input = parsed->input;
  const std::array<std::uint8_t, kOptionBytes>& option_bytes = parsed->option_bytes;
  RemeshOptions options = choose(option_bytes, input.triangles.size());
  const bool test_mode = options.check_invariants;
  std::size_t decimation_faces = std::numeric_limits<std::size_t>::max();

  for (const std::optional<Stage> stop : {std::optional(Stage::low_valence), std::optional(Stage::subdivide),
                                          std::optional(Stage::high_valence), std::optional(Stage::decimate),
                                          std::optional<Stage>()}) {
    options.stop_after = stop;
    // Test mode only changes decimation, which the last two runs repeat: once is enough.
    options.check_invariants = test_mode && !stop && decimation_faces <= kMaxCheckedDecimationFaces;
    const Outcome ref = run("reference", mesh567::reference::remesh, input, options);
    compare(ref, run("optimized", mesh567::optimized::remesh, input, options),
            stop ? mesh567::stage_name(*stop) : "none");
    if (stop == Stage::high_valence && std::holds_alternative<RemeshResult>(ref)) {
      decimation_faces = std::get<RemeshResult>(ref).mesh.triangles.size();
    }
  }
  return 0;
}
