#pragma once
// The one exception type of the library: bad input and broken preconditions.
// Numerical outcomes (no convergence, singular Jacobians) are statuses in
// result structs, never exceptions (STYLE.md, rule 4).
#include <concepts>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace cartrailer {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// Throws Error(message) when `condition` is false. The message is only turned
// into a std::string on failure, so a check with a literal message allocates
// nothing when it holds (hot loops call it; STYLE.md rule 6).
inline void Require(bool condition, const char* message) {
  if (!condition) [[unlikely]] throw Error(message);
}

// For a message that is already built (cold paths: input validation).
inline void Require(bool condition, const std::string& message) {
  if (!condition) [[unlikely]] throw Error(message);
}

// Throws Error(make_message()) when `condition` is false: a message with
// values in it, built only on failure. Hot paths write
//   Require(ok, [&] { return "f: x has " + std::to_string(n) + " entries"; });
template <class MakeMessage>
  requires std::is_invocable_r_v<std::string, MakeMessage&>
inline void Require(bool condition, MakeMessage&& make_message) {
  if (!condition) [[unlikely]] throw Error(make_message());
}

}  // namespace cartrailer
