#include "core/io/text_lines.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

namespace mesh567::io {

namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

//! from_chars rejects a leading '+', which many exporters write.
std::string_view without_plus(std::string_view token) noexcept {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+') {
    token.remove_prefix(1);
  }
  return token;
}

}  // namespace

LineReader::LineReader(std::string_view text) : text_(text) {
  if (text_.substr(0, kUtf8Bom.size()) == kUtf8Bom) {
    pos_ = kUtf8Bom.size();
  }
}

std::optional<std::string_view> LineReader::next() {
  if (pos_ >= text_.size()) {
    return std::nullopt;
  }
  const char* begin = text_.data() + pos_;
  const std::size_t left = text_.size() - pos_;
  const auto* newline = static_cast<const char*>(std::memchr(begin, '\n', left));
  std::size_t length = newline != nullptr ? static_cast<std::size_t>(newline - begin) : left;
  pos_ += newline != nullptr ? length + 1 : length;
  if (length > 0 && begin[length - 1] == '\r') {
    --length;
  }
  ++line_;
  return std::string_view(begin, length);
}

std::optional<std::string_view> TokenReader::next() {
  for (;;) {
    const std::string_view token = take_token(rest_);
    if (!token.empty()) {
      return token;
    }
    const std::optional<std::string_view> line = lines_.next();
    if (!line) {
      return std::nullopt;
    }
    rest_ = *line;
  }
}

std::string_view take_token(std::string_view& line) noexcept {
  std::size_t begin = 0;
  while (begin < line.size() && is_blank(line[begin])) {
    ++begin;
  }
  std::size_t end = begin;
  while (end < line.size() && !is_blank(line[end])) {
    ++end;
  }
  const std::string_view token = line.substr(begin, end - begin);
  line.remove_prefix(end);
  return token;
}

std::string_view strip_comment(std::string_view line) noexcept {
  const std::size_t hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

std::optional<double> parse_finite_double(std::string_view token) noexcept {
  token = without_plus(token);
  double value = 0.0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> parse_int64(std::string_view token) noexcept {
  token = without_plus(token);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) {
    return std::nullopt;
  }
  return value;
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kShown = 40;
  constexpr std::string_view kHex = "0123456789abcdef";
  std::string text = "'";
  // Control bytes would garble a terminal; they are shown as \xNN instead.
  for (const char c : token.substr(0, kShown)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20U || byte == 0x7fU) {
      text += "\\x";
      text += kHex[byte >> 4U];
      text += kHex[byte & 0xfU];
    } else {
      text += c;
    }
  }
  if (token.size() > kShown) {
    text += "...";
  }
  return text + "'";
}

}  // namespace mesh567::io
