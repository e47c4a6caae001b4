#pragma once
// The case files of the repository (cases/**/*.toml) as test inputs: the case loader
// (vca::casefile::load_case) is called in cases.cpp only.
#include <filesystem>
#include <string>

#include <vca/mesh/problem.hpp>

namespace vca::test {

/// The source tree's path of @p rel, e.g. source_path("cases/examples/iron_sphere.toml").
std::filesystem::path source_path(const std::string& rel);

/// The problem of cases/@p rel (e.g. "examples/solenoid_air.toml") at the case's own coil
/// position, converted to SI and validated as `vca solve` reads it.
mesh::Problem case_problem(const std::string& rel);

}  // namespace vca::test
