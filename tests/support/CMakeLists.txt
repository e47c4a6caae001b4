# Fixtures shared between test folders (vca_test_support) and the case-test runner (case_check).
add_library(vca_test_support STATIC cases.cpp)
add_library(vca::test_support ALIAS vca_test_support)
target_include_directories(vca_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vca_test_support PUBLIC vca::mesh vca::solver vca::casefile)
target_compile_definitions(vca_test_support PRIVATE VCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vca_set_warnings(vca_test_support)

# case_check: runs a case through `vca` and compares its output JSON with CASE.expected.json
# (cases/CMakeLists.txt registers one ctest per case file with it).
add_executable(case_check case_check.cpp)
target_link_libraries(case_check PRIVATE nlohmann_json::nlohmann_json)
vca_set_warnings(case_check)

# Self-tests of the comparer (compare-only mode on testdata/output.json): within tolerance passes;
# a mismatch, a missing key, a non-number and a quantity without a tolerance basis fail.
set(_td ${CMAKE_CURRENT_SOURCE_DIR}/testdata)
add_test(NAME case_check.within_tolerance COMMAND case_check --expected ${_td}/ok.expected.json --json ${_td}/output.json)
foreach(bad mismatch missing_key not_a_number no_basis)
  add_test(NAME case_check.rejects_${bad}
           COMMAND case_check --expected ${_td}/${bad}.expected.json --json ${_td}/output.json)
  set_tests_properties(case_check.rejects_${bad} PROPERTIES WILL_FAIL TRUE)
endforeach()
set_property(TEST case_check.within_tolerance case_check.rejects_mismatch case_check.rejects_missing_key
             case_check.rejects_not_a_number case_check.rejects_no_basis PROPERTY LABELS unit)
