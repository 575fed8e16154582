#include "core/io/read_obj.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/input_error.hpp"
#include "core/io/face_collector.hpp"
#include "core/io/text_lines.hpp"

namespace mesh567::io {

namespace {

constexpr std::array<const char*, 7> kVertexFields = {"x", "y", "z", "fourth value", "fifth value",
                                                      "sixth value", "seventh value"};

class ObjParser {
 public:
  ObjParser(std::string_view bytes, const std::string& name, const ReadOptions& options)
      : lines_(bytes), name_(name), options_(options), faces_(name, FaceCollector::Place::line, 1) {}

  ReadReport parse() {
    while (const std::optional<std::string_view> line = lines_.next()) {
      const std::uint64_t line_number = lines_.line();
      std::string_view text = *line;
      if (!text.empty() && text.back() == '\\') {
        text = join_continued(text);
      }
      statement(strip_comment(text), line_number);
    }
    ReadReport report;
    report.format = MeshFormat::obj;
    report.polygons_triangulated = faces_.finish(soup_, options_.max_faces);
    if (colored_ == soup_.positions.size()) {
      soup_.colors = std::move(colors_);
    }
    report.soup = std::move(soup_);
    return report;
  }

 private:
  [[noreturn]] void fail(std::uint64_t line, const std::string& message) const {
    throw InputError({name_, line, std::nullopt}, message);
  }

  //! A '\' before the line break continues the statement on the next line; errors name its first line.
  std::string_view join_continued(std::string_view text) {
    joined_.assign(text.substr(0, text.size() - 1));
    while (const std::optional<std::string_view> more = lines_.next()) {
      joined_ += ' ';
      if (more->empty() || more->back() != '\\') {
        joined_ += *more;
        break;
      }
      joined_ += more->substr(0, more->size() - 1);
    }
    return joined_;
  }

  void statement(std::string_view text, std::uint64_t line) {
    const std::string_view keyword = take_token(text);
    if (keyword == "v") {
      vertex(text, line);
    } else if (keyword == "f") {
      face(text, line);
    }
  }

  void vertex(std::string_view text, std::uint64_t line) {
    std::array<double, 7> values{};
    std::array<std::string_view, 7> tokens{};
    std::size_t count = 0;
    for (std::string_view token = take_token(text); !token.empty(); token = take_token(text)) {
      if (count == values.size()) {
        fail(line, "vertex has more than 7 numbers; 'v' takes x y z, x y z w or x y z r g b");
      }
      const std::optional<double> value = parse_finite_double(token);
      if (!value) {
        fail(line, std::string("expected a finite number for the vertex's ") + kVertexFields[count] +
                       ", found " + quoted(token));
      }
      tokens[count] = token;
      values[count++] = *value;
    }
    if (count < 3) {
      fail(line, "vertex has " + std::to_string(count) + " coordinates; 'v' needs x y z");
    }
    if (count == 5 || count == 7) {
      fail(line, "vertex has " + std::to_string(count) +
                     " numbers; 'v' takes x y z, x y z w or x y z r g b");
    }
    if (soup_.positions.size() == std::numeric_limits<VertexIndex>::max()) {
      fail(line, "more vertices than 32-bit indices can address");
    }
    soup_.positions.push_back({values[0], values[1], values[2]});
    Rgb color;
    if (count == 6) {
      color = {channel(values[3], tokens[3], line), channel(values[4], tokens[4], line),
               channel(values[5], tokens[5], line)};
      ++colored_;
    }
    colors_.push_back(color);
  }

  std::uint8_t channel(double value, std::string_view token, std::uint64_t line) const {
    if (!(value >= 0.0 && value <= 1.0)) {
      fail(line, "vertex colour " + quoted(token) + " is outside 0..1");
    }
    return static_cast<std::uint8_t>(std::lround(value * 255.0));
  }

  void face(std::string_view text, std::uint64_t line) {
    corners_.clear();
    for (std::string_view token = take_token(text); !token.empty(); token = take_token(text)) {
      corners_.push_back(corner(token, line));
    }
    if (faces_.size() >= options_.max_faces) {
      fail(line, "the mesh has more faces than the face limit of " + std::to_string(options_.max_faces));
    }
    faces_.add(corners_, line);
  }

  VertexIndex corner(std::string_view token, std::uint64_t line) const {
    const std::size_t slash = token.find('/');
    const std::string_view index_text = token.substr(0, slash);
    if (slash != std::string_view::npos && !valid_attribute_indices(token.substr(slash + 1))) {
      fail(line, "face vertex " + quoted(token) + " is not v, v/vt, v//vn or v/vt/vn");
    }
    const std::optional<std::int64_t> index = parse_int64(index_text);
    if (!index) {
      fail(line, "expected a vertex index, found " + quoted(token));
    }
    const auto count = static_cast<std::int64_t>(soup_.positions.size());
    if (*index == 0) {
      fail(line, "face index 0 is not allowed: OBJ indices start at 1 (negative ones count back)");
    }
    if (*index < 0) {
      if (*index < -count) {
        fail(line, "relative face index " + std::to_string(*index) + " reaches before the first vertex (" +
                       std::to_string(count) + " defined so far)");
      }
      return static_cast<VertexIndex>(count + *index);
    }
    if (*index > std::int64_t{std::numeric_limits<VertexIndex>::max()}) {
      fail(line, "face index " + std::to_string(*index) + " is larger than 32-bit indices allow");
    }
    return static_cast<VertexIndex>(*index - 1);
  }

  //! The "vt", "/vn" or "vt/vn" after the first slash; the values are not used but must be integers.
  static bool valid_attribute_indices(std::string_view rest) {
    const std::size_t slash = rest.find('/');
    const std::string_view texture = rest.substr(0, slash);
    if (!texture.empty() && !parse_int64(texture)) {
      return false;
    }
    if (slash == std::string_view::npos) {
      return !texture.empty();
    }
    const std::string_view normal = rest.substr(slash + 1);
    return parse_int64(normal).has_value();
  }

  LineReader lines_;
  const std::string& name_;
  const ReadOptions& options_;
  FaceCollector faces_;
  TriangleSoup soup_;
  std::vector<Rgb> colors_;
  std::size_t colored_ = 0;
  std::string joined_;
  std::vector<VertexIndex> corners_;
};

}  // namespace

ReadReport read_obj(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  return ObjParser(bytes, name, options).parse();
}

}  // namespace mesh567::io
