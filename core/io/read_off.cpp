#include "core/io/read_off.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "core/input_error.hpp"
#include "core/io/declared_size.hpp"
#include "core/io/face_collector.hpp"
#include "core/io/text_lines.hpp"

namespace mesh567::io {

namespace {

struct Header {
  bool texture = false;
  bool color = false;
  bool normal = false;
};

class OffParser {
 public:
  OffParser(std::string_view bytes, const std::string& name, const ReadOptions& options)
      : bytes_(bytes), lines_(bytes), name_(name), options_(options),
        faces_(name, FaceCollector::Place::line, 0) {}

  ReadReport parse() {
    std::string_view text = content_line([] { return std::string("the OFF header keyword"); });
    const std::uint64_t keyword_line = lines_.line();
    header_ = keyword(take_token(text), keyword_line);
    if (text.find_first_not_of(" \t\r\f\v") == std::string_view::npos) {
      text = content_line([] { return std::string("the vertex and face counts"); });
    }
    counts(text, lines_.line());
    for (std::uint64_t i = 0; i < vertex_count_; ++i) {
      vertex(i);
    }
    for (std::uint64_t i = 0; i < face_count_; ++i) {
      face(i);
    }
    ReadReport report;
    report.format = MeshFormat::off;
    report.polygons_triangulated = faces_.finish(soup_, options_.max_faces);
    report.soup = std::move(soup_);
    return report;
  }

 private:
  [[noreturn]] void fail(std::uint64_t line, const std::string& message) const {
    throw InputError({name_, line, std::nullopt}, message);
  }

  //! The next line with something other than blanks and a comment on it; `expected` names what it should
  //! hold when the file ends first (a callable, so that the words are only made for the error).
  template <class Expected>
  std::string_view content_line(const Expected& expected) {
    while (const std::optional<std::string_view> line = lines_.next()) {
      const std::string_view text = strip_comment(*line);
      if (text.find_first_not_of(" \t\r\f\v") != std::string_view::npos) {
        return text;
      }
    }
    // An empty file has no line to name, but its end is on line 1 as far as a reader of it can tell.
    fail(std::max<std::uint64_t>(lines_.line(), 1), "file ends where " + expected() + " should be");
  }

  Header keyword(std::string_view word, std::uint64_t line) const {
    Header header;
    std::string_view rest = word;
    if (rest.substr(0, 2) == "ST") {
      header.texture = true;
      rest.remove_prefix(2);
    }
    if (rest.substr(0, 1) == "C") {
      header.color = true;
      rest.remove_prefix(1);
    }
    if (rest.substr(0, 1) == "N") {
      header.normal = true;
      rest.remove_prefix(1);
    }
    if (rest == "4OFF" || rest == "nOFF") {
      fail(line, quoted(word) + " (vertices of other than 3 dimensions) is not supported");
    }
    if (rest != "OFF") {
      fail(line, "expected the keyword OFF (or COFF, NOFF, STOFF...), found " + quoted(word));
    }
    return header;
  }

  void counts(std::string_view text, std::uint64_t line) {
    std::array<std::uint64_t, 3> values{};
    std::size_t found = 0;
    for (std::string_view token = take_token(text); !token.empty(); token = take_token(text)) {
      const std::optional<std::int64_t> value = parse_int64(token);
      if (found == values.size() || !value || *value < 0) {
        fail(line, "expected the vertex, face and edge counts (non-negative integers), found " + quoted(token));
      }
      values[found++] = static_cast<std::uint64_t>(*value);
    }
    if (found < 2) {
      fail(line, "expected the vertex, face and edge counts, found only " + std::to_string(found) + " number");
    }
    vertex_count_ = values[0];
    face_count_ = values[1];
    if (vertex_count_ > std::numeric_limits<VertexIndex>::max()) {
      fail(line, std::to_string(vertex_count_) + " vertices are more than 32-bit indices can address");
    }
    if (face_count_ > options_.max_faces) {
      fail(line, "the header declares " + std::to_string(face_count_) + " faces, more than the face limit of " +
                     std::to_string(options_.max_faces));
    }
    // A vertex is at least 3 tokens and a face at least 4 ("3 i j k").
    const std::uint64_t left = bytes_.size() - lines_.offset();
    const std::optional<std::uint64_t> tokens = add_product(3 * vertex_count_, face_count_, 4);
    const std::uint64_t needed = tokens ? min_text_bytes(*tokens) : std::numeric_limits<std::uint64_t>::max();
    if (needed > left) {
      fail(line, "the header declares " + std::to_string(vertex_count_) + " vertices and " +
                     std::to_string(face_count_) + " faces, which need at least " + std::to_string(needed) +
                     " bytes, but only " + std::to_string(left) + " bytes follow");
    }
    soup_.positions.reserve(static_cast<std::size_t>(vertex_count_));
    if (header_.color) {
      soup_.colors.reserve(static_cast<std::size_t>(vertex_count_));
    }
    faces_.reserve(face_count_, 3 * face_count_);
  }

  void vertex(std::uint64_t index) {
    std::string_view text = content_line(
        [&] { return "vertex " + std::to_string(index) + " of " + std::to_string(vertex_count_); });
    const std::uint64_t line = lines_.line();
    std::array<std::string_view, 12> tokens{};
    std::size_t count = 0;
    for (std::string_view token = take_token(text); !token.empty(); token = take_token(text)) {
      if (count == tokens.size()) {
        fail(line, "vertex line has more than " + std::to_string(tokens.size()) + " numbers");
      }
      tokens[count++] = token;
    }
    const std::size_t fixed = std::size_t{3} + (header_.normal ? 3U : 0U) + (header_.texture ? 2U : 0U);
    const bool three_channels = header_.color && count == fixed + 3;
    const bool four_channels = header_.color && count == fixed + 4;
    if (header_.color ? !(three_channels || four_channels) : count != fixed) {
      fail(line, "vertex line has " + std::to_string(count) + " numbers; expected " + expected_layout());
    }
    std::array<double, 3> xyz{};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const std::optional<double> value = parse_finite_double(tokens[axis]);
      if (!value) {
        fail(line, std::string("expected a finite number for the vertex's ") + "xyz"[axis] + ", found " +
                       quoted(tokens[axis]));
      }
      xyz[axis] = *value;
    }
    soup_.positions.push_back({xyz[0], xyz[1], xyz[2]});
    if (header_.color) {
      soup_.colors.push_back(color(std::span(tokens).subspan(header_.normal ? 6 : 3, 3), line));
    }
  }

  std::string expected_layout() const {
    std::string layout = "x y z";
    if (header_.normal) layout += " nx ny nz";
    if (header_.color) layout += " r g b [a]";
    if (header_.texture) layout += " s t";
    return layout;
  }

  //! Integers are 0..255; any value written with a point or exponent makes the colour 0..1 numbers.
  Rgb color(std::span<const std::string_view> channels, std::uint64_t line) const {
    bool integers = true;
    for (const std::string_view channel : channels) {
      integers = integers && parse_int64(channel).has_value();
    }
    std::array<std::uint8_t, 3> rgb{};
    for (std::size_t i = 0; i < 3; ++i) {
      if (integers) {
        const std::int64_t value = *parse_int64(channels[i]);
        if (value < 0 || value > 255) {
          fail(line, "vertex colour " + quoted(channels[i]) + " is outside 0..255");
        }
        rgb[i] = static_cast<std::uint8_t>(value);
        continue;
      }
      const std::optional<double> value = parse_finite_double(channels[i]);
      if (!value || !(*value >= 0.0 && *value <= 1.0)) {
        fail(line, "vertex colour " + quoted(channels[i]) + " is not a number in 0..1 (or an integer in 0..255)");
      }
      rgb[i] = static_cast<std::uint8_t>(std::lround(*value * 255.0));
    }
    return {rgb[0], rgb[1], rgb[2]};
  }

  void face(std::uint64_t index) {
    std::string_view text =
        content_line([&] { return "face " + std::to_string(index) + " of " + std::to_string(face_count_); });
    const std::uint64_t line = lines_.line();
    const std::string_view count_token = take_token(text);
    const std::optional<std::int64_t> count = parse_int64(count_token);
    if (!count || *count < 0) {
      fail(line, "expected the face's vertex count, found " + quoted(count_token));
    }
    corners_.clear();
    for (std::int64_t i = 0; i < *count; ++i) {
      const std::string_view token = take_token(text);
      if (token.empty()) {
        fail(line, "face declares " + std::to_string(*count) + " vertices but lists " + std::to_string(i));
      }
      const std::optional<std::int64_t> corner = parse_int64(token);
      if (!corner) {
        fail(line, "expected a vertex index, found " + quoted(token));
      }
      if (*corner < 0 || static_cast<std::uint64_t>(*corner) >= vertex_count_) {
        fail(line, "face refers to vertex " + std::to_string(*corner) + " but the file has " +
                       std::to_string(vertex_count_) + " vertices (numbered from 0)");
      }
      corners_.push_back(static_cast<VertexIndex>(*corner));
    }
    faces_.add(corners_, line);
  }

  std::string_view bytes_;
  LineReader lines_;
  const std::string& name_;
  const ReadOptions& options_;
  FaceCollector faces_;
  Header header_;
  std::uint64_t vertex_count_ = 0;
  std::uint64_t face_count_ = 0;
  TriangleSoup soup_;
  std::vector<VertexIndex> corners_;
};

}  // namespace

ReadReport read_off(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  return OffParser(bytes, name, options).parse();
}

}  // namespace mesh567::io
