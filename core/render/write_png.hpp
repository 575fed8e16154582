#pragma once
//! PNG encoding of an Image (stb_image_write), and writing it atomically.

#include <filesystem>
#include <string>

#include "core/render/image.hpp"

namespace mesh567::render {

//! The PNG file's bytes: 8-bit RGB, deterministic for equal images. Throws std::runtime_error when the
//! encoder fails (it runs out of memory).
std::string encode_png(const Image& image);

//! Writes encode_png(image) to `path` with write_file_atomically (no partial file on failure; OutputError).
void write_png(const std::filesystem::path& path, const Image& image);

}  // namespace mesh567::render
