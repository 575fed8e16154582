#pragma once
//! The check that keeps a reader from allocating for counts its input cannot hold: a file declaring 10^9
//! vertices in 100 bytes is rejected before any vector is sized.

#include <cstdint>
#include <optional>

namespace mesh567::io {

//! count * bytes_each + already, or nullopt when that overflows 64 bits.
std::optional<std::uint64_t> add_product(std::uint64_t already, std::uint64_t count,
                                         std::uint64_t bytes_each) noexcept;

//! The fewest bytes text holding `tokens` whitespace-separated tokens can take: one character each and a
//! separator between neighbours. Saturates instead of overflowing.
constexpr std::uint64_t min_text_bytes(std::uint64_t tokens) noexcept {
  constexpr std::uint64_t kMax = ~std::uint64_t{0};
  return tokens == 0 ? 0 : tokens > kMax / 2 ? kMax : 2 * tokens - 1;
}

}  // namespace mesh567::io
