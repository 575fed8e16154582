#pragma once
//! The error every reader and every input check throws for untrusted input. Its what() is the text the
//! command-line tool prints after "error: ", e.g. "bunny.obj:17: face index 0 is not allowed".

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace mesh567 {

//! Where in a file a problem sits: a 1-based line for text formats, a byte offset for binary ones, or
//! neither when the problem concerns the file as a whole (or a mesh element, named in the message).
struct InputLocation {
  std::string file;
  std::optional<std::uint64_t> line;
  std::optional<std::uint64_t> byte_offset;
};

class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, const std::string& message)
      : std::runtime_error(format(where, message)), where_(std::move(where)), message_(message) {}

  const InputLocation& where() const noexcept { return where_; }
  //! The message without the location prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  static std::string format(const InputLocation& where, const std::string& message) {
    // Built with append() rather than operator+: GCC 12 reports a false -Wrestrict on the latter.
    std::string text;
    text.append(where.file.empty() ? "<input>" : where.file);
    if (where.line) {
      text.append(":").append(std::to_string(*where.line));
    } else if (where.byte_offset) {
      text.append(": byte ").append(std::to_string(*where.byte_offset));
    }
    text.append(": ").append(message);
    return text;
  }

  InputLocation where_;
  std::string message_;
};

}  // namespace mesh567
