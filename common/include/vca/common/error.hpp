#pragma once
// Error types. Library code throws; only main() turns an exception into an exit code:
//   InputError  -> exit 2 (a case file, table or option is wrong; nothing is written)
//   SolverError -> exit 3 (no convergence, matrix not positive definite, inverted element, ...)
//   anything else, InternalError included -> exit 4 (a bug: an internal invariant does not hold)
#include <stdexcept>
#include <string>

namespace vca::common {

/// A problem with user input, located as precisely as the parser allows.
class InputError : public std::runtime_error {
 public:
  /// @param file  the file the problem is in ("" if it is a command-line option)
  /// @param key   dotted key path, e.g. "cvca.r_mm" or "region[2].polygon_mm"
  /// @param line  1-based source line, 0 if unknown
  /// @param reason what is wrong, in words a user understands
  InputError(std::string file, std::string key, int line, std::string reason);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, key_, reason_;
  int line_;
};

/// Numerical trouble in the solver; the message carries the diagnostics.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A broken internal invariant (a bug, never bad input): thrown by VCA_ASSERT
/// (<vca/common/assert.hpp>); main() reports it as an internal error, exit 4.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// @p s cut to at most @p max bytes (at a UTF-8 character boundary) with "... (N characters)"
/// appended when cut: a 5 000-character value is not echoed whole in a message.
std::string clip(const std::string& s, std::size_t max = 80);

inline constexpr int exit_ok = 0;
inline constexpr int exit_input_error = 2;
inline constexpr int exit_solver_error = 3;
inline constexpr int exit_internal_error = 4;

}  // namespace vca::common
