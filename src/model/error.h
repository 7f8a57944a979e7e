#pragma once
// The one exception type of the library: bad input and broken preconditions.
// Numerical outcomes (no convergence, singular Jacobians) are statuses in
// result structs, never exceptions (STYLE.md, rule 4).
#include <stdexcept>
#include <string>

namespace cartrailer {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// Throws Error(message) when `condition` is false.
inline void Require(bool condition, const std::string& message) {
  if (!condition) throw Error(message);
}

}  // namespace cartrailer
