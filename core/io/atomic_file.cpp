#include "core/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <random>
#include <string>

#include "core/io/output_error.hpp"

namespace mesh567 {

namespace {

[[noreturn]] void fail(const std::filesystem::path& destination, const std::string& what, int error) {
  throw OutputError("cannot write " + destination.string() + ": " + what + ": " + std::strerror(error));
}

//! The descriptor is closed and the file unlinked unless release() is called.
class TemporaryFile {
 public:
  TemporaryFile(std::filesystem::path path, int descriptor) : path_(std::move(path)), descriptor_(descriptor) {}
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (descriptor_ >= 0) {
      ::close(descriptor_);
    }
    if (!released_) {
      ::unlink(path_.c_str());
    }
  }

  int descriptor() const noexcept { return descriptor_; }
  const std::filesystem::path& path() const noexcept { return path_; }
  //! Closes the descriptor, returning 0 or the errno of a failed close.
  int close() noexcept {
    const int result = ::close(descriptor_);
    descriptor_ = -1;
    return result == 0 ? 0 : errno;
  }
  void release() noexcept { released_ = true; }

 private:
  std::filesystem::path path_;
  int descriptor_;
  bool released_ = false;
};

TemporaryFile create_beside(const std::filesystem::path& destination) {
  static std::atomic<unsigned> counter{0};
  std::random_device entropy;
  const std::filesystem::path folder = destination.has_parent_path() ? destination.parent_path() : ".";
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string unique = std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
                               std::to_string(entropy());
    std::filesystem::path path = folder / ("." + destination.filename().string() + ".tmp-" + unique);
    const int descriptor = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (descriptor >= 0) {
      return TemporaryFile(std::move(path), descriptor);
    }
    const int error = errno;
    if (error != EEXIST) {
      fail(destination, "cannot create a temporary file in " + folder.string(), error);
    }
  }
  fail(destination, "cannot find an unused temporary name in " + folder.string(), EEXIST);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& destination, std::string_view bytes) {
  if (destination.filename().empty()) {
    throw OutputError("cannot write " + destination.string() + ": the path names no file");
  }
  TemporaryFile temporary = create_beside(destination);
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t result = ::write(temporary.descriptor(), bytes.data() + written, bytes.size() - written);
    if (result < 0) {
      const int error = errno;
      if (error == EINTR) {
        continue;
      }
      fail(destination, "writing " + temporary.path().string() + " failed", error);
    }
    written += static_cast<std::size_t>(result);
  }
  if (::fsync(temporary.descriptor()) != 0) {
    const int error = errno;
    fail(destination, "flushing " + temporary.path().string() + " failed", error);
  }
  if (const int error = temporary.close(); error != 0) {
    fail(destination, "closing " + temporary.path().string() + " failed", error);
  }
  if (::rename(temporary.path().c_str(), destination.c_str()) != 0) {
    const int error = errno;
    fail(destination, "renaming the temporary file over it failed", error);
  }
  temporary.release();
}

}  // namespace mesh567
