#include "core/io/write_mesh.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "core/io/atomic_file.hpp"

namespace mesh567 {

namespace {

void check_writable(const TriangleSoup& soup) {
  if (!soup.colors.empty() && soup.colors.size() != soup.positions.size()) {
    throw std::invalid_argument("write_mesh: colors must be empty or one per vertex");
  }
  for (const Vec3& p : soup.positions) {
    if (!is_finite(p)) {
      throw std::invalid_argument("write_mesh: a vertex position is not finite");
    }
  }
  for (const Triangle& t : soup.triangles) {
    for (const VertexIndex corner : t) {
      if (corner >= soup.positions.size()) {
        throw std::invalid_argument("write_mesh: a triangle index is out of range");
      }
    }
  }
}

void append_number(std::string& out, double value) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), end);
}

void append_number(std::string& out, std::uint64_t value) {
  std::array<char, 24> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), end);
}

void append_position(std::string& out, const Vec3& p) {
  append_number(out, p.x);
  out += ' ';
  append_number(out, p.y);
  out += ' ';
  append_number(out, p.z);
}

std::string obj_bytes(const TriangleSoup& soup) {
  std::string out = "# mesh567\n";
  for (std::size_t i = 0; i < soup.positions.size(); ++i) {
    out += "v ";
    append_position(out, soup.positions[i]);
    if (!soup.colors.empty()) {
      // The reader rounds channel * 255, which recovers the byte from the shortest decimal of byte / 255.
      for (const std::uint8_t channel : {soup.colors[i].r, soup.colors[i].g, soup.colors[i].b}) {
        out += ' ';
        append_number(out, static_cast<double>(channel) / 255.0);
      }
    }
    out += '\n';
  }
  for (const Triangle& t : soup.triangles) {
    out += 'f';
    for (const VertexIndex corner : t) {
      out += ' ';
      append_number(out, std::uint64_t{corner} + 1);
    }
    out += '\n';
  }
  return out;
}

std::string off_bytes(const TriangleSoup& soup) {
  std::string out = soup.colors.empty() ? "OFF\n" : "COFF\n";
  append_number(out, std::uint64_t{soup.positions.size()});
  out += ' ';
  append_number(out, std::uint64_t{soup.triangles.size()});
  out += " 0\n";
  for (std::size_t i = 0; i < soup.positions.size(); ++i) {
    append_position(out, soup.positions[i]);
    if (!soup.colors.empty()) {
      for (const std::uint8_t channel : {soup.colors[i].r, soup.colors[i].g, soup.colors[i].b}) {
        out += ' ';
        append_number(out, std::uint64_t{channel});
      }
      out += " 255";
    }
    out += '\n';
  }
  for (const Triangle& t : soup.triangles) {
    out += '3';
    for (const VertexIndex corner : t) {
      out += ' ';
      append_number(out, std::uint64_t{corner});
    }
    out += '\n';
  }
  return out;
}

template <class T>
void append_little_endian(std::string& out, T value) {
  auto bytes = std::bit_cast<std::array<char, sizeof(T)>>(value);
  if constexpr (std::endian::native == std::endian::big) {
    std::reverse(bytes.begin(), bytes.end());
  }
  out.append(bytes.data(), bytes.size());
}

std::string ply_bytes(const TriangleSoup& soup) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment mesh567\nelement vertex ";
  append_number(out, std::uint64_t{soup.positions.size()});
  out += "\nproperty double x\nproperty double y\nproperty double z\n";
  if (!soup.colors.empty()) {
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  out += "element face ";
  append_number(out, std::uint64_t{soup.triangles.size()});
  out += "\nproperty list uchar uint vertex_indices\nend_header\n";
  out.reserve(out.size() + soup.positions.size() * 27 + soup.triangles.size() * 13);
  for (std::size_t i = 0; i < soup.positions.size(); ++i) {
    append_little_endian(out, soup.positions[i].x);
    append_little_endian(out, soup.positions[i].y);
    append_little_endian(out, soup.positions[i].z);
    if (!soup.colors.empty()) {
      out += static_cast<char>(soup.colors[i].r);
      out += static_cast<char>(soup.colors[i].g);
      out += static_cast<char>(soup.colors[i].b);
    }
  }
  for (const Triangle& t : soup.triangles) {
    out += static_cast<char>(3);
    for (const VertexIndex corner : t) {
      append_little_endian(out, corner);
    }
  }
  return out;
}

}  // namespace

std::string write_mesh_to_bytes(const TriangleSoup& soup, MeshFormat format) {
  check_writable(soup);
  switch (format) {
    case MeshFormat::obj: return obj_bytes(soup);
    case MeshFormat::off: return off_bytes(soup);
    case MeshFormat::ply: return ply_bytes(soup);
    case MeshFormat::stl: break;
  }
  throw std::invalid_argument("write_mesh: STL is not writable (it cannot share vertices); use OBJ, OFF or PLY");
}

void write_mesh(const std::filesystem::path& path, const TriangleSoup& soup) {
  const std::optional<MeshFormat> format = format_from_extension(path);
  if (!format || *format == MeshFormat::stl) {
    throw OutputError("cannot write " + path.string() + ": the extension must be .obj, .off or .ply");
  }
  write_file_atomically(path, write_mesh_to_bytes(soup, *format));
}

}  // namespace mesh567
