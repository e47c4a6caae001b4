// libFuzzer target: the case-file reader (issue 13). Any input is written to a file and read by
// casefile::load_case(); an InputError is the expected answer to bad input, anything else (another
// exception, a signal, a sanitizer report) is a bug. Built and run by tests/fuzz/run.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include <vca/casefile/case.hpp>
#include <vca/common/error.hpp>
#include <vca/common/log.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/vca_fuzz_case_" + std::to_string(::getpid()) + ".toml";
  static const bool quiet = [] {
    vca::common::log::set_level(vca::common::log::Level::Error);
    return true;
  }();
  (void)quiet;
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)vca::casefile::load_case(path);
  } catch (const vca::common::InputError&) {
  }
  return 0;
}
