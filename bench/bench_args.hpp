#pragma once
// Argument handling shared by the benchmark drivers (issue 11): every bench prints its usage line
// for --help / -h (stdout, exit 0) and for an argument it does not understand (stderr, exit 2),
// instead of guessing (std::atoi("--help") == 0 repeats made bench_sweep dereference an empty
// result) or ignoring it.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

#include <fmt/format.h>

namespace vca::bench {

class Args {
 public:
  /// @p usage: the usage line without "usage: ", e.g. "bench_sweep [repeats] [threads]".
  /// Prints it and exits 0 if any argument is --help or -h.
  Args(int argc, char** argv, std::string usage) : argc_(argc), argv_(argv), usage_(std::move(usage)) {
    for (int i = 1; i < argc; ++i)
      if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
        std::printf("usage: %s\n", usage_.c_str());
        std::exit(0);
      }
  }

  int count() const { return argc_ - 1; }  ///< arguments after the program name
  bool has(int i) const { return i < argc_; }
  std::string str(int i) const { return argv_[i]; }

  /// Exit 2 with the reason and the usage line if there are more than @p n arguments.
  void at_most(int n) const {
    if (count() > n) fail("unexpected argument '{}'", argv_[n + 1]);
  }
  /// Exit 2 with the reason and the usage line if there are fewer than @p n arguments.
  void at_least(int n) const {
    if (count() == 0 && n > 0) fail("missing arguments");
    if (count() < n) fail("too few arguments");
  }

  /// argv[i] as an integer >= @p min (whole argument, base 10); exit 2 otherwise.
  long integer(int i, long min) const {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(argv_[i], &end, 10);
    if (end == argv_[i] || *end != '\0' || errno != 0 || v < min)
      fail("'{}' is not an integer >= {}", argv_[i], min);
    return v;
  }
  /// argv[i] as a finite number (whole argument); exit 2 otherwise.
  double number(int i) const { return number(argv_[i]); }
  double number(const std::string& text) const {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || errno != 0 || !(v - v == 0))
      fail("'{}' is not a number", text);
    return v;
  }

  /// Prints "PROGRAM: reason" and the usage line to stderr and exits 2 (fmt-style @p reason;
  /// fmt rather than operator+: GCC 12 warns falsely, -Wrestrict, on chained string appends).
  template <typename... T>
  [[noreturn]] void fail(fmt::format_string<T...> reason, T&&... args) const {
    std::fprintf(stderr, "%s: %s\nusage: %s\n", argv_[0], fmt::format(reason, std::forward<T>(args)...).c_str(),
                 usage_.c_str());
    std::exit(2);
  }

 private:
  int argc_;
  char** argv_;
  std::string usage_;
};

}  // namespace vca::bench
