#include "core/io/read_ply.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "core/input_error.hpp"
#include "core/io/declared_size.hpp"
#include "core/io/face_collector.hpp"
#include "core/io/text_lines.hpp"

namespace mesh567::io {

namespace {

enum class Scalar { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<Scalar> scalar_from_name(std::string_view name) {
  if (name == "char" || name == "int8") return Scalar::int8;
  if (name == "uchar" || name == "uint8") return Scalar::uint8;
  if (name == "short" || name == "int16") return Scalar::int16;
  if (name == "ushort" || name == "uint16") return Scalar::uint16;
  if (name == "int" || name == "int32") return Scalar::int32;
  if (name == "uint" || name == "uint32") return Scalar::uint32;
  if (name == "float" || name == "float32") return Scalar::float32;
  if (name == "double" || name == "float64") return Scalar::float64;
  return std::nullopt;
}

std::size_t size_of(Scalar type) {
  switch (type) {
    case Scalar::int8:
    case Scalar::uint8: return 1;
    case Scalar::int16:
    case Scalar::uint16: return 2;
    case Scalar::int32:
    case Scalar::uint32:
    case Scalar::float32: return 4;
    case Scalar::float64: return 8;
  }
  return 8;
}

bool is_integer(Scalar type) { return type != Scalar::float32 && type != Scalar::float64; }

//! What the reader does with a property's values.
enum class Role { skip, x, y, z, red, green, blue, corners };

struct Property {
  std::string name;
  Scalar type = Scalar::uint8;
  std::optional<Scalar> count_type;  //!< set for a list property
  Role role = Role::skip;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  std::uint64_t line = 0;
};

//! Which entry a value belongs to; only put into words when an error needs it, since that is rare.
struct Entry {
  const Element& element;
  std::uint64_t index;
};

std::string describe(const Entry& entry) {
  return "element '" + entry.element.name + "' entry " + std::to_string(entry.index) + " of " +
         std::to_string(entry.element.count);
}

enum class Encoding { ascii, little_endian, big_endian };

struct Header {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;
  std::uint64_t lines = 0;
  std::optional<std::size_t> vertex;
  std::optional<std::size_t> face;
  bool colors = false;
};

//! Values of the ascii body, one token each.
class AsciiSource {
 public:
  AsciiSource(std::string_view body, const std::string& name, std::uint64_t header_lines)
      : tokens_(body), name_(name), header_lines_(header_lines) {}

  static constexpr FaceCollector::Place kPlace = FaceCollector::Place::line;
  std::uint64_t where() const { return header_lines_ + std::max<std::uint64_t>(tokens_.line(), 1); }
  //! The line of the value read last.
  std::uint64_t last_where() const { return where(); }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError({name_, where(), std::nullopt}, message);
  }

  double real(Scalar, const char* what, const Entry& context) {
    const std::string_view token = take(context);
    const std::optional<double> value = parse_finite_double(token);
    if (!value) {
      fail("expected a finite number for " + std::string(what) + " of " + describe(context) + ", found " + quoted(token));
    }
    return *value;
  }

  std::int64_t integer(Scalar type, const char* what, const Entry& context) {
    const std::string_view token = take(context);
    const std::optional<std::int64_t> value = parse_int64(token);
    if (!value || !fits(*value, type)) {
      fail("expected an integer of the declared type for " + std::string(what) + " of " + describe(context) + ", found " +
           quoted(token));
    }
    return *value;
  }

  void skip(Scalar, std::uint64_t count, const Entry& context) {
    for (std::uint64_t i = 0; i < count; ++i) {
      take(context);
    }
  }

 private:
  static bool fits(std::int64_t value, Scalar type) {
    switch (type) {
      case Scalar::int8: return value >= -128 && value <= 127;
      case Scalar::uint8: return value >= 0 && value <= 255;
      case Scalar::int16: return value >= -32768 && value <= 32767;
      case Scalar::uint16: return value >= 0 && value <= 65535;
      case Scalar::int32: return value >= std::numeric_limits<std::int32_t>::min() &&
                                 value <= std::numeric_limits<std::int32_t>::max();
      case Scalar::uint32: return value >= 0 && value <= std::numeric_limits<std::uint32_t>::max();
      case Scalar::float32:
      case Scalar::float64: return true;
    }
    return true;
  }

  std::string_view take(const Entry& context) {
    const std::optional<std::string_view> token = tokens_.next();
    if (!token) {
      fail("file ends inside " + describe(context));
    }
    return *token;
  }

  TokenReader tokens_;
  const std::string& name_;
  std::uint64_t header_lines_;
};

//! Values of a binary body in either byte order.
class BinarySource {
 public:
  BinarySource(std::string_view body, const std::string& name, std::size_t body_offset, bool big_endian)
      : body_(body), name_(name), body_offset_(body_offset), swap_(big_endian != (std::endian::native == std::endian::big)) {}

  static constexpr FaceCollector::Place kPlace = FaceCollector::Place::byte;
  std::uint64_t where() const { return body_offset_ + pos_; }
  //! The offset where the value read last starts.
  std::uint64_t last_where() const { return body_offset_ + last_; }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError({name_, std::nullopt, where()}, message);
  }

  double real(Scalar type, const char* what, const Entry& context) {
    need(size_of(type), context);
    const std::uint64_t at = where();
    double value = 0.0;
    switch (type) {
      case Scalar::float32: value = static_cast<double>(std::bit_cast<float>(raw<std::uint32_t>())); break;
      case Scalar::float64: value = std::bit_cast<double>(raw<std::uint64_t>()); break;
      default: value = static_cast<double>(read_integer(type)); break;
    }
    if (!std::isfinite(value)) {
      throw InputError({name_, std::nullopt, at}, std::string(what) + " of " + describe(context) + " is not a finite number");
    }
    return value;
  }

  std::int64_t integer(Scalar type, const char*, const Entry& context) {
    need(size_of(type), context);
    return read_integer(type);
  }

  void skip(Scalar type, std::uint64_t count, const Entry& context) {
    const std::optional<std::uint64_t> bytes = add_product(0, count, size_of(type));
    if (!bytes || *bytes > body_.size() - pos_) {
      fail("file ends inside " + describe(context));
    }
    pos_ += static_cast<std::size_t>(*bytes);
  }

 private:
  void need(std::size_t bytes, const Entry& context) const {
    if (bytes > body_.size() - pos_) {
      fail("file ends inside " + describe(context));
    }
  }

  template <class T>
  T raw() {
    std::array<char, sizeof(T)> buffer{};
    std::memcpy(buffer.data(), body_.data() + pos_, sizeof(T));
    last_ = pos_;
    pos_ += sizeof(T);
    if (swap_) {
      std::reverse(buffer.begin(), buffer.end());
    }
    return std::bit_cast<T>(buffer);
  }

  std::int64_t read_integer(Scalar type) {
    switch (type) {
      case Scalar::int8: return std::bit_cast<std::int8_t>(raw<std::uint8_t>());
      case Scalar::uint8: return raw<std::uint8_t>();
      case Scalar::int16: return std::bit_cast<std::int16_t>(raw<std::uint16_t>());
      case Scalar::uint16: return raw<std::uint16_t>();
      case Scalar::int32: return std::bit_cast<std::int32_t>(raw<std::uint32_t>());
      case Scalar::uint32: return raw<std::uint32_t>();
      case Scalar::float32:
      case Scalar::float64: break;
    }
    fail("internal: integer read of a floating-point property");
  }

  std::string_view body_;
  const std::string& name_;
  std::size_t body_offset_;
  bool swap_;
  std::size_t pos_ = 0;
  std::size_t last_ = 0;
};

class HeaderParser {
 public:
  HeaderParser(std::string_view bytes, const std::string& name, const ReadOptions& options)
      : bytes_(bytes), lines_(bytes), name_(name), options_(options) {}

  Header parse() {
    const std::optional<std::string_view> magic = lines_.next();
    std::string_view first = magic.value_or("");
    if (take_token(first) != "ply" || !take_token(first).empty()) {
      fail(1, "not a PLY file: the first line must be 'ply'");
    }
    bool have_format = false;
    for (;;) {
      const std::optional<std::string_view> line = lines_.next();
      if (!line) {
        fail(lines_.line(), "file ends inside the header (no 'end_header' line)");
      }
      std::string_view text = *line;
      const std::string_view keyword = take_token(text);
      if (keyword == "end_header") {
        break;
      }
      if (keyword == "format") {
        format(text);
        have_format = true;
      } else if (keyword == "element") {
        element(text);
      } else if (keyword == "property") {
        property(text);
      } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
        fail(lines_.line(), "unknown header line starting with " + quoted(keyword));
      }
    }
    if (!have_format) {
      fail(lines_.line(), "the header has no 'format' line");
    }
    header_.body_offset = lines_.offset();
    header_.lines = lines_.line();
    assign_roles();
    check_sizes();
    return std::move(header_);
  }

 private:
  [[noreturn]] void fail(std::uint64_t line, const std::string& message) const {
    throw InputError({name_, line, std::nullopt}, message);
  }

  void format(std::string_view text) {
    const std::string_view encoding = take_token(text);
    const std::string_view version = take_token(text);
    if (encoding == "ascii") {
      header_.encoding = Encoding::ascii;
    } else if (encoding == "binary_little_endian") {
      header_.encoding = Encoding::little_endian;
    } else if (encoding == "binary_big_endian") {
      header_.encoding = Encoding::big_endian;
    } else {
      fail(lines_.line(), "unknown PLY format " + quoted(encoding) +
                              "; expected ascii, binary_little_endian or binary_big_endian");
    }
    if (version != "1.0") {
      fail(lines_.line(), "unsupported PLY version " + quoted(version) + "; only 1.0 is known");
    }
  }

  void element(std::string_view text) {
    Element element;
    element.name = std::string(take_token(text));
    const std::string_view count_token = take_token(text);
    const std::optional<std::int64_t> count = parse_int64(count_token);
    if (element.name.empty() || !count || *count < 0 || !take_token(text).empty()) {
      fail(lines_.line(), "expected 'element NAME COUNT' with a non-negative count");
    }
    element.count = static_cast<std::uint64_t>(*count);
    element.line = lines_.line();
    header_.elements.push_back(std::move(element));
  }

  void property(std::string_view text) {
    if (header_.elements.empty()) {
      fail(lines_.line(), "a property must follow an 'element' line");
    }
    Property property;
    std::string_view type = take_token(text);
    if (type == "list") {
      const std::string_view count_type = take_token(text);
      property.count_type = scalar_from_name(count_type);
      if (!property.count_type || !is_integer(*property.count_type)) {
        fail(lines_.line(), "list count type " + quoted(count_type) + " is not an integer type");
      }
      type = take_token(text);
    }
    const std::optional<Scalar> scalar = scalar_from_name(type);
    if (!scalar) {
      fail(lines_.line(), "unknown property type " + quoted(type));
    }
    property.type = *scalar;
    property.name = std::string(take_token(text));
    if (property.name.empty() || !take_token(text).empty()) {
      fail(lines_.line(), "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
    }
    header_.elements.back().properties.push_back(std::move(property));
  }

  //! Finds the vertex and face elements and marks the properties the reader keeps.
  void assign_roles() {
    for (std::size_t i = 0; i < header_.elements.size(); ++i) {
      Element& element = header_.elements[i];
      if (element.name == "vertex" || element.name == "face") {
        std::optional<std::size_t>& slot = element.name == "vertex" ? header_.vertex : header_.face;
        if (slot) {
          fail(element.line, "a second '" + element.name + "' element");
        }
        slot = i;
      }
    }
    if (header_.vertex) {
      vertex_roles(header_.elements[*header_.vertex]);
    }
    if (header_.face) {
      face_roles(header_.elements[*header_.face]);
      if (!header_.vertex) {
        fail(header_.elements[*header_.face].line, "faces but no 'vertex' element");
      }
    }
  }

  void vertex_roles(Element& element) {
    constexpr std::array<std::pair<const char*, Role>, 6> kRoles = {
        {{"x", Role::x}, {"y", Role::y}, {"z", Role::z}, {"red", Role::red}, {"green", Role::green}, {"blue", Role::blue}}};
    for (const auto& [name, role] : kRoles) {
      for (Property& property : element.properties) {
        if (property.name == name && !property.count_type) {
          property.role = role;
          break;
        }
      }
    }
    for (const Role axis : {Role::x, Role::y, Role::z}) {
      if (std::none_of(element.properties.begin(), element.properties.end(),
                       [&](const Property& p) { return p.role == axis; })) {
        fail(element.line, std::string("element 'vertex' has no scalar property '") +
                               (axis == Role::x ? "x" : axis == Role::y ? "y" : "z") + "'");
      }
    }
    // Colours are kept only as the usual three uchar channels; anything else is skipped.
    std::size_t channels = 0;
    for (Property& property : element.properties) {
      const bool channel = property.role == Role::red || property.role == Role::green || property.role == Role::blue;
      if (channel && property.type != Scalar::uint8) {
        property.role = Role::skip;
      } else if (channel) {
        ++channels;
      }
    }
    header_.colors = channels == 3;
    if (!header_.colors) {
      for (Property& property : element.properties) {
        if (property.role == Role::red || property.role == Role::green || property.role == Role::blue) {
          property.role = Role::skip;
        }
      }
    }
    if (element.count > std::numeric_limits<VertexIndex>::max()) {
      fail(element.line, std::to_string(element.count) + " vertices are more than 32-bit indices can address");
    }
  }

  void face_roles(Element& element) {
    for (const char* name : {"vertex_indices", "vertex_index"}) {
      for (Property& property : element.properties) {
        if (property.name == name) {
          if (!property.count_type || !is_integer(property.type)) {
            fail(element.line, "property '" + property.name + "' must be a list of integers");
          }
          property.role = Role::corners;
          break;
        }
      }
      if (std::any_of(element.properties.begin(), element.properties.end(),
                      [](const Property& p) { return p.role == Role::corners; })) {
        break;
      }
    }
    if (std::none_of(element.properties.begin(), element.properties.end(),
                     [](const Property& p) { return p.role == Role::corners; })) {
      fail(element.line, "element 'face' has no list property 'vertex_indices' (or 'vertex_index')");
    }
    if (element.count > options_.max_faces) {
      fail(element.line, "the header declares " + std::to_string(element.count) +
                             " faces, more than the face limit of " + std::to_string(options_.max_faces));
    }
  }

  //! The least each element can take: a scalar one token or its size, a list its count (and a face's
  //! corner list three entries).
  void check_sizes() const {
    const bool ascii = header_.encoding == Encoding::ascii;
    const std::uint64_t left = bytes_.size() - header_.body_offset;
    std::uint64_t total = 0;
    for (const Element& element : header_.elements) {
      std::uint64_t each = 0;
      for (const Property& property : element.properties) {
        if (ascii) {
          each += property.role == Role::corners ? 4 : 1;
        } else if (property.count_type) {
          each += size_of(*property.count_type) + (property.role == Role::corners ? 3 * size_of(property.type) : 0);
        } else {
          each += size_of(property.type);
        }
      }
      const std::optional<std::uint64_t> sum = add_product(total, element.count, each);
      const std::uint64_t needed = !sum ? std::numeric_limits<std::uint64_t>::max() : ascii ? min_text_bytes(*sum) : *sum;
      if (needed > left) {
        fail(element.line, "element '" + element.name + "' declares " + std::to_string(element.count) +
                               " entries, which with the elements before it need at least " +
                               std::to_string(needed) + " bytes, but only " + std::to_string(left) +
                               " bytes follow the header");
      }
      total = *sum;
    }
  }

  std::string_view bytes_;
  LineReader lines_;
  const std::string& name_;
  const ReadOptions& options_;
  Header header_;
};

template <class Source>
class BodyReader {
 public:
  BodyReader(Source& source, const Header& header, const std::string& name)
      : source_(source), header_(header), faces_(name, Source::kPlace, 0) {}

  std::uint64_t read(TriangleSoup& soup, std::uint64_t max_faces) {
    for (std::size_t i = 0; i < header_.elements.size(); ++i) {
      const Element& element = header_.elements[i];
      if (header_.vertex == i) {
        vertices(element, soup);
      } else if (header_.face == i) {
        face_list(element);
      } else {
        skip(element);
      }
    }
    return faces_.finish(soup, max_faces);
  }

 private:
  void vertices(const Element& element, TriangleSoup& soup) {
    soup.positions.reserve(static_cast<std::size_t>(element.count));
    if (header_.colors) {
      soup.colors.reserve(static_cast<std::size_t>(element.count));
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      const Entry context{element, i};
      Vec3 position;
      Rgb color;
      for (const Property& property : element.properties) {
        switch (property.role) {
          case Role::x: position.x = source_.real(property.type, "x", context); break;
          case Role::y: position.y = source_.real(property.type, "y", context); break;
          case Role::z: position.z = source_.real(property.type, "z", context); break;
          case Role::red: color.r = channel(property, "red", context); break;
          case Role::green: color.g = channel(property, "green", context); break;
          case Role::blue: color.b = channel(property, "blue", context); break;
          case Role::skip:
          case Role::corners: skip(property, context); break;
        }
      }
      soup.positions.push_back(position);
      if (header_.colors) {
        soup.colors.push_back(color);
      }
    }
  }

  std::uint8_t channel(const Property& property, const char* what, const Entry& context) {
    return static_cast<std::uint8_t>(source_.integer(property.type, what, context));
  }

  void face_list(const Element& element) {
    faces_.reserve(element.count, 3 * element.count);
    for (std::uint64_t i = 0; i < element.count; ++i) {
      const Entry context{element, i};
      for (const Property& property : element.properties) {
        if (property.role != Role::corners) {
          skip(property, context);
          continue;
        }
        const std::int64_t count = source_.integer(*property.count_type, "the vertex count", context);
        const std::uint64_t where = source_.last_where();
        if (count < 0) {
          source_.fail("negative vertex count " + std::to_string(count) + " in " + describe(context));
        }
        corners_.clear();
        for (std::int64_t k = 0; k < count; ++k) {
          const std::int64_t corner = source_.integer(property.type, "a vertex index", context);
          if (corner < 0 || static_cast<std::uint64_t>(corner) > std::numeric_limits<VertexIndex>::max()) {
            source_.fail("vertex index " + std::to_string(corner) + " in " + describe(context) + " is out of range");
          }
          corners_.push_back(static_cast<VertexIndex>(corner));
        }
        faces_.add(corners_, where);
      }
    }
  }

  void skip(const Property& property, const Entry& context) {
    if (!property.count_type) {
      source_.skip(property.type, 1, context);
      return;
    }
    const std::int64_t count = source_.integer(*property.count_type, "a list count", context);
    if (count < 0) {
      source_.fail("negative list count " + std::to_string(count) + " in " + describe(context));
    }
    source_.skip(property.type, static_cast<std::uint64_t>(count), context);
  }

  //! Each property takes at least one byte or token, so this loop is bounded by the input's size, except
  //! for an element without properties, which takes nothing however many entries it declares.
  void skip(const Element& element) {
    if (element.properties.empty()) {
      return;
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      const Entry context{element, i};
      for (const Property& property : element.properties) {
        skip(property, context);
      }
    }
  }

  Source& source_;
  const Header& header_;
  FaceCollector faces_;
  std::vector<VertexIndex> corners_;
};

}  // namespace

ReadReport read_ply(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  const Header header = HeaderParser(bytes, name, options).parse();
  const std::string_view body = bytes.substr(header.body_offset);
  ReadReport report;
  report.format = MeshFormat::ply;
  if (header.encoding == Encoding::ascii) {
    AsciiSource source(body, name, header.lines);
    report.polygons_triangulated = BodyReader<AsciiSource>(source, header, name).read(report.soup, options.max_faces);
  } else {
    BinarySource source(body, name, header.body_offset, header.encoding == Encoding::big_endian);
    report.polygons_triangulated = BodyReader<BinarySource>(source, header, name).read(report.soup, options.max_faces);
  }
  return report;
}

}  // namespace mesh567::io
