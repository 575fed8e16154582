// Reads a mesh, remeshes it, writes it and prints its statistics, through the installed public header only.
#include <cstdio>
#include <iostream>

#include <mesh567/mesh567.hpp>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: consumer IN OUT\n";
    return 2;
  }
  try {
    const mesh567::ReadReport input = mesh567::read_mesh(argv[1]);
    const mesh567::RemeshResult result = mesh567::remesh(input.soup, {});
    mesh567::write_mesh(argv[2], result.mesh);
    const mesh567::MeshStats stats = mesh567::compute_stats(result.mesh);
    std::cout << "share_567 " << stats.share_567 << " genus " << stats.genus << " faces " << stats.faces << '\n';
    return stats.share_567 == 1.0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}
