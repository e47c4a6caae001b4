// libFuzzer target: the CSV reader (issue 13). InputError is the expected answer to bad input;
// anything else is a bug. Built and run by tests/fuzz/run.sh.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const auto nan : {vca::common::CsvNan::Reject, vca::common::CsvNan::Allow}) {
    std::istringstream in(text);
    try {
      const vca::common::CsvTable t = vca::common::parse_csv(in, "fuzz.csv", nan);
      for (const auto& row : t.rows)
        if (row.size() != t.columns.size()) __builtin_trap();  // the reader's own invariant
    } catch (const vca::common::InputError&) {
    }
  }
  return 0;
}
