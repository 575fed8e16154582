// Writes one benchmark input to a mesh file, so that the whole command-line pipeline (read, convert,
// decimate, enhance, write) can be timed on exactly what the in-process benchmarks use (see inputs.hpp):
//   write_input sphere FACES OUT              irregular_sphere(FACES)
//   write_input torus GENUS FACES OUT         irregular_torus(GENUS, FACES)
//   write_input subdivided MESH LEVELS OUT    midpoint_subdivision(cgal_mesh(MESH), LEVELS)
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "bench/inputs.hpp"
#include "core/io/write_mesh.hpp"

namespace {

// The input that the arguments name, or nothing (an empty soup) when they do not fit a mode.
mesh567::TriangleSoup input(const std::vector<std::string>& args) {
  using namespace mesh567::bench;
  if (args.size() == 2 && args[0] == "sphere") return irregular_sphere(std::stoul(args[1]));
  if (args.size() == 3 && args[0] == "torus") return irregular_torus(std::stoi(args[1]), std::stoul(args[2]));
  if (args.size() == 3 && args[0] == "subdivided") return midpoint_subdivision(cgal_mesh(args[1]), std::stoi(args[2]));
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    const mesh567::TriangleSoup soup = args.empty() ? mesh567::TriangleSoup{} : input({args.begin(), args.end() - 1});
    if (soup.triangles.empty()) {
      std::cerr << "usage: write_input sphere FACES OUT | torus GENUS FACES OUT | subdivided MESH LEVELS OUT\n"
                   "(a subdivided MESH must be in the benchmarks' mesh folder)\n";
      return 2;
    }
    mesh567::write_mesh(args.back(), soup);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
