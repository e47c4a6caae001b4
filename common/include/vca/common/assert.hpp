#pragma once
// VCA_ASSERT(cond, msg): a check of an internal invariant, something that holds unless vca has a
// bug (an index in range, two arrays of the same size). Never for user input: bad input is an
// InputError with file/key/line, numerical trouble a SolverError, and both are checked always.
//
// Active when VCA_ENABLE_ASSERTS is defined: CMake defines it for every target in a Debug build
// (CMAKE_BUILD_TYPE=Debug) and, in any build type, with -DVCA_ASSERTS=ON (default OFF). Off, the
// condition is not evaluated (it still has to compile), so a check costs nothing in Release.
//
// On failure it throws vca::InternalError "file:line: internal error: assertion 'cond' failed:
// msg" rather than aborting: the exception unwinds like any other, so OutputDir removes its
// staged files (nothing half-written), parallel_for passes it to its caller, main() prints it and
// exits 4, and a test can EXPECT_THROW it. (Inside a noexcept function or a destructor it ends in
// std::terminate, which prints the same message.)
#include <string_view>

#include <vca/common/error.hpp>

namespace vca::common::detail {
/// Throws InternalError naming @p file, @p line, @p condition and @p message.
[[noreturn]] void assert_failed(const char* condition, std::string_view message, const char* file, int line);
}  // namespace vca::common::detail

#if defined(VCA_ENABLE_ASSERTS)
#define VCA_ASSERT(cond, msg) \
  (static_cast<bool>(cond) ? static_cast<void>(0) : ::vca::common::detail::assert_failed(#cond, (msg), __FILE__, __LINE__))
#else
#define VCA_ASSERT(cond, msg) static_cast<void>(sizeof(static_cast<bool>(cond)))
#endif

namespace vca::common {
/// True if VCA_ASSERT checks in this translation unit (Debug build or VCA_ASSERTS=ON).
constexpr bool asserts_enabled =  // not inline: may differ between translation units
#if defined(VCA_ENABLE_ASSERTS)
    true;
#else
    false;
#endif
}  // namespace vca::common
