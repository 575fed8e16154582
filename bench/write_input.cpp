// Writes one benchmark input to a mesh file, so that the whole command-line pipeline (read, convert,
// decimate, enhance, write) can be timed on exactly what the in-process benchmarks use:
//   write_input sphere FACES OUT.ply     (irregular_sphere, see inputs.hpp)
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "bench/inputs.hpp"
#include "core/io/write_mesh.hpp"

int main(int argc, char** argv) {
  if (argc != 4 || std::string(argv[1]) != "sphere") {
    std::cerr << "usage: write_input sphere FACES OUT\n";
    return 2;
  }
  try {
    mesh567::write_mesh(argv[3], mesh567::bench::irregular_sphere(std::stoul(argv[2])));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
