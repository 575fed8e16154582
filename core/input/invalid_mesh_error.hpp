#pragma once
//! The InputError of a mesh that reads but is not what the pipelines accept: it carries the problem as a
//! kind, so that a front end can add its own advice (the command line's "try --weld", "try --repair").

#include <string>
#include <utility>

#include "core/input_error.hpp"
#include "core/validate.hpp"

namespace mesh567 {

class InvalidMeshError : public InputError {
 public:
  InvalidMeshError(const std::string& file, Problem problem)
      : InputError({file, std::nullopt, std::nullopt}, problem.message), problem_(std::move(problem)) {}

  //! The first problem of the mesh's validation, in ProblemKind's order.
  const Problem& problem() const noexcept { return problem_; }

 private:
  Problem problem_;
};

}  // namespace mesh567
