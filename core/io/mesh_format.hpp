#pragma once
//! The mesh file formats the readers and writers know.

#include <filesystem>
#include <optional>

namespace mesh567 {

enum class MeshFormat { obj, off, ply, stl };

//! The format named by the path's extension (".obj", ".off", ".ply", ".stl", in any letter case), or
//! nullopt for any other extension or none. Does not touch the file system.
std::optional<MeshFormat> format_from_extension(const std::filesystem::path& path);

}  // namespace mesh567
