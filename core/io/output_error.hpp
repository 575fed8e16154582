#pragma once
//! The error a writer throws when the destination cannot be written; its message names the path.

#include <stdexcept>

namespace mesh567 {

class OutputError : public std::runtime_error {
  using runtime_error::runtime_error;
};

}  // namespace mesh567
