#pragma once
//! Replacing a file all at once: readers of the destination see the old file or the complete new one.

#include <filesystem>
#include <string_view>

namespace mesh567 {

//! Writes `bytes` to a new file beside `destination` (same folder, unique name created exclusively),
//! flushes it to disk and renames it over `destination`. On any failure the temporary file is removed,
//! `destination` is left as it was, and OutputError is thrown naming `destination` and the reason.
//! POSIX only. O(bytes).
void write_file_atomically(const std::filesystem::path& destination, std::string_view bytes);

}  // namespace mesh567
