#pragma once
// One function per section of report.html (report.cpp lists them in order). Each returns the
// section's inner HTML; a missing output is a "not available" line, never an error.
#include <string>

#include "document.hpp"

namespace vca::report::section {

struct Context {
  Document& doc;
  std::string generated_utc;
  std::string dir_name;
  std::string case_sha256;  ///< run.json's, or the case file hashed now; "" if neither
  std::string case_sha256_source;
};

std::string case_requirements(Context& c);
std::string verdicts(Context& c);
std::string pareto(Context& c);
std::string geometry(Context& c);
std::string fields(Context& c);
std::string sweep(Context& c);
std::string magnet(Context& c);
std::string dynamics(Context& c);
std::string discrepancies(Context& c);
std::string provenance(Context& c);

}  // namespace vca::report::section
