#pragma once
// CGAL's real meshes for the optimized tests: every closed manifold .off file in MESH567_REAL_MESH_DIR
// with at most `max_faces` faces (unreadable or open files are skipped with a note on stdout).

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "core/io/read_mesh.hpp"
#include "core/validate.hpp"

namespace mesh567::verify {

inline std::vector<std::pair<std::string, TriangleSoup>> real_meshes(const std::string& dir_name, std::size_t max_faces) {
  std::vector<std::pair<std::string, TriangleSoup>> meshes;
  const std::filesystem::path dir = dir_name;
  if (dir.empty() || !std::filesystem::is_directory(dir)) return meshes;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".off") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    TriangleSoup soup;
    try {
      soup = read_mesh(file).soup;
    } catch (const std::exception& e) {
      std::cout << file.filename().string() << ": not readable (" << e.what() << "), skipped\n";
      continue;
    }
    drop_unreferenced_vertices(soup);
    if (!validate(soup).valid) {
      std::cout << file.filename().string() << ": not a closed manifold, skipped\n";
      continue;
    }
    if (soup.triangles.size() > max_faces) continue;
    meshes.emplace_back(file.filename().string(), std::move(soup));
  }
  return meshes;
}

}  // namespace mesh567::verify
