#include "core/io/declared_size.hpp"

#include <limits>

namespace mesh567::io {

std::optional<std::uint64_t> add_product(std::uint64_t already, std::uint64_t count,
                                         std::uint64_t bytes_each) noexcept {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  if (bytes_each != 0 && count > kMax / bytes_each) {
    return std::nullopt;
  }
  const std::uint64_t product = count * bytes_each;
  if (product > kMax - already) {
    return std::nullopt;
  }
  return already + product;
}

}  // namespace mesh567::io
