#include <vca/test_support/cases.hpp>

#include <vca/casefile/case.hpp>

namespace vca::test {

std::filesystem::path source_path(const std::string& rel) { return std::filesystem::path(VCA_SOURCE_DIR) / rel; }

mesh::Problem case_problem(const std::string& rel) {
  const auto c = casefile::load_case(source_path("cases") / rel);
  return c.model.problem_at(c.default_x());
}

}  // namespace vca::test

#include <vca/test_support/paper_case.hpp>

namespace vca::test {

const casefile::Case& paper_case() {
  static const casefile::Case c = casefile::load_case(source_path("cases/paper_cvca.toml"));
  return c;
}

}  // namespace vca::test
