#pragma once
// cases/paper_cvca.toml, loaded once per test process (the tests that build candidates, tolerance
// samples or problems from the paper's design).
#include <vca/casefile/case.hpp>

namespace vca::test {

/// The paper case (cases/paper_cvca.toml), loaded on first use.
const casefile::Case& paper_case();

}  // namespace vca::test
