#include "core/io/read_mesh.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "core/input_error.hpp"
#include "core/io/read_obj.hpp"
#include "core/io/read_off.hpp"
#include "core/io/read_ply.hpp"
#include "core/io/read_stl.hpp"
#include "core/io/text_lines.hpp"
#include "core/weld.hpp"

namespace mesh567 {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw InputError({file, std::nullopt, std::nullopt}, message);
}

std::string read_whole_file(const std::filesystem::path& path, const std::string& name) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    fail(name, "cannot open: no such file");
  }
  if (std::filesystem::is_directory(status)) {
    fail(name, "cannot read: it is a directory, not a mesh file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    fail(name, "cannot read: not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fail(name, std::string("cannot open: ") + std::strerror(errno));
  }
  std::string bytes;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0 || !in) {
    fail(name, "cannot read: the file's size is unknown");
  }
  bytes.resize(static_cast<std::size_t>(size));
  in.read(bytes.data(), size);
  if (in.gcount() != size) {
    fail(name, "cannot read: the file changed or could not be read to its end");
  }
  return bytes;
}

//! Reads OBJ or OFF. These are text, and a file that fails to read as one while its start is not text
//! (an image, a binary mesh under a text format's name) is best told so: the reader's own complaint
//! would be about unknown statements or a missing keyword. Only then is the start looked at, so a text
//! file with a Latin-1 comment still reads, and an error on a later line than that byte is reported as it is.
template <class Reader>
ReadReport read_text(std::string_view bytes, const char* format, const std::string& name, const ReadOptions& options,
                     Reader reader) {
  const auto not_text = [&](std::optional<std::uint64_t> error_line) {
    const std::optional<std::size_t> at = io::first_non_text_byte(bytes);
    if (!at || (error_line && io::line_at(bytes, *at) < *error_line)) {
      return;
    }
    throw InputError({name, io::line_at(bytes, *at), std::nullopt},
                     std::string("not a text ") + format + " file (byte " + std::to_string(*at) + " is 0x" +
                         io::hex_byte(static_cast<unsigned char>(bytes[*at])) + ")");
  };
  ReadReport report;
  try {
    report = reader(bytes, name, options);
  } catch (const InputError& error) {
    not_text(error.where().line.value_or(1));
    throw;
  }
  if (report.soup.triangles.empty()) {
    not_text(std::nullopt);
  }
  return report;
}

}  // namespace

ReadReport read_mesh(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string name = path.string();
  const std::optional<MeshFormat> format = format_from_extension(path);
  if (!format) {
    fail(name, "unknown mesh format " + (path.has_extension() ? "'" + path.extension().string() + "'" : "(no extension)") +
                   "; expected .obj, .off, .ply or .stl");
  }
  return read_mesh_from_bytes(read_whole_file(path, name), *format, name, options);
}

ReadReport read_mesh_from_bytes(std::string_view bytes, MeshFormat format, const std::string& name,
                                const ReadOptions& options) {
  ReadReport report;
  switch (format) {
    case MeshFormat::obj: report = read_text(bytes, "OBJ", name, options, io::read_obj); break;
    case MeshFormat::off: report = read_text(bytes, "OFF", name, options, io::read_off); break;
    case MeshFormat::ply: report = io::read_ply(bytes, name, options); break;
    case MeshFormat::stl: report = io::read_stl(bytes, name, options); break;
  }
  if (report.soup.triangles.empty()) {
    fail(name, "the file contains no faces");
  }
  if (options.weld || format == MeshFormat::stl) {
    const WeldResult weld = weld_coincident_vertices(report.soup);
    report.vertices_merged = weld.vertices_merged;
    report.faces_dropped = weld.faces_dropped;
    if (report.soup.triangles.empty()) {
      fail(name, "all " + std::to_string(weld.faces_dropped) +
                     " faces collapsed when coincident vertices were merged (every face is degenerate)");
    }
  }
  return report;
}

}  // namespace mesh567
