#pragma once
//! Exact rational numbers on 64-bit integers, for the barycentric coordinates of refinement patterns and
//! for the checkers that prove a refinement has zero geometric error. Every result is kept in lowest
//! terms with a positive denominator; any intermediate that does not fit in 64 bits throws
//! std::overflow_error instead of silently wrapping (the values in this project have denominators of a
//! few hundred thousand at most).

#include <compare>
#include <cstdint>
#include <numeric>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mesh567 {

class Rational {
 public:
  constexpr Rational() = default;

  //! n / d in lowest terms. Throws std::invalid_argument for d == 0, std::overflow_error when d or n is
  //! INT64_MIN (its negation does not exist). Implicit from an integer, so that `r + 1` reads naturally.
  constexpr Rational(std::int64_t n, std::int64_t d = 1) : num_(n), den_(d) {
    if (d == 0) throw std::invalid_argument("rational with zero denominator");
    if (n == INT64_MIN || d == INT64_MIN) throw std::overflow_error("rational component INT64_MIN");
    normalize();
  }

  //! Parses "p/q" or "p" (optional leading '-'). Throws std::invalid_argument for anything else.
  static Rational parse(std::string_view text) {
    const auto slash = text.find('/');
    const std::int64_t n = parse_integer(text.substr(0, slash));
    const std::int64_t d = slash == std::string_view::npos ? 1 : parse_integer(text.substr(slash + 1));
    return Rational(n, d);
  }

  constexpr std::int64_t num() const { return num_; }
  constexpr std::int64_t den() const { return den_; }

  //! double(num) / double(den): the correctly rounded quotient whenever both fit in 53 bits, which is
  //! checked, so that every implementation converts a coordinate to the same double.
  double to_double() const {
    constexpr std::int64_t kExact = std::int64_t{1} << 53;
    if (num_ > kExact || num_ < -kExact || den_ > kExact) {
      throw std::overflow_error("rational too large for an exact double conversion");
    }
    return static_cast<double>(num_) / static_cast<double>(den_);
  }

  friend constexpr Rational operator+(const Rational& a, const Rational& b) {
    const std::int64_t g = std::gcd(a.den_, b.den_);
    const std::int64_t n = add(mul(a.num_, b.den_ / g), mul(b.num_, a.den_ / g));
    return Rational(n, mul(a.den_, b.den_ / g));
  }
  friend constexpr Rational operator-(const Rational& a) { return Rational(negate(a.num_), a.den_); }
  friend constexpr Rational operator-(const Rational& a, const Rational& b) { return a + (-b); }
  friend constexpr Rational operator*(const Rational& a, const Rational& b) {
    // Cross-cancelling first keeps intermediates as small as the result allows.
    const std::int64_t g1 = std::gcd(a.num_, b.den_);
    const std::int64_t g2 = std::gcd(b.num_, a.den_);
    const std::int64_t s1 = g1 == 0 ? 1 : g1;
    const std::int64_t s2 = g2 == 0 ? 1 : g2;
    return Rational(mul(a.num_ / s1, b.num_ / s2), mul(a.den_ / s2, b.den_ / s1));
  }
  friend constexpr Rational operator/(const Rational& a, const Rational& b) {
    if (b.num_ == 0) throw std::invalid_argument("rational division by zero");
    return a * Rational(b.den_, b.num_);
  }
  constexpr Rational& operator+=(const Rational& b) { return *this = *this + b; }
  constexpr Rational& operator-=(const Rational& b) { return *this = *this - b; }
  constexpr Rational& operator*=(const Rational& b) { return *this = *this * b; }

  friend constexpr bool operator==(const Rational&, const Rational&) = default;
  friend constexpr std::strong_ordering operator<=>(const Rational& a, const Rational& b) {
    return (a - b).num_ <=> 0;
  }

  constexpr int sign() const { return num_ > 0 ? 1 : (num_ < 0 ? -1 : 0); }

  friend std::ostream& operator<<(std::ostream& out, const Rational& r) {
    out << r.num_;
    if (r.den_ != 1) out << '/' << r.den_;
    return out;
  }

 private:
  static constexpr std::int64_t mul(std::int64_t a, std::int64_t b) {
    std::int64_t r = 0;
    if (__builtin_mul_overflow(a, b, &r)) throw std::overflow_error("rational multiplication overflows int64");
    return r;
  }
  static constexpr std::int64_t add(std::int64_t a, std::int64_t b) {
    std::int64_t r = 0;
    if (__builtin_add_overflow(a, b, &r)) throw std::overflow_error("rational addition overflows int64");
    return r;
  }
  static constexpr std::int64_t negate(std::int64_t a) { return mul(a, -1); }

  static std::int64_t parse_integer(std::string_view text) {
    std::size_t used = 0;
    const std::string copy(text);
    std::int64_t value = 0;
    try {
      value = std::stoll(copy, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (copy.empty() || used != copy.size()) {
      throw std::invalid_argument("not a rational: '" + copy + "'");
    }
    return value;
  }

  constexpr void normalize() {
    if (den_ < 0) {
      num_ = negate(num_);
      den_ = negate(den_);
    }
    const std::int64_t g = std::gcd(num_, den_);
    num_ /= g;
    den_ /= g;
  }

  std::int64_t num_ = 0;
  std::int64_t den_ = 1;
};

}  // namespace mesh567
