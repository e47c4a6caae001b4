# Case tests (docs/case-format.md, "Case tests"; docs/validation.md, "Case tests"): every case file
# cases/**/*.toml (except the material library, cases/materials/) is one ctest, label `case`,
# named case.<path with / -> .> (cases/examples/iron_sphere.toml -> case.examples.iron_sphere).
# The test runs the case through `vca` with tests/support/case_check and compares scalars of the
# output JSON with CASE.expected.json beside the case file.
#
# A case file without its expected file, or an expected file without its case, is still
# registered, as a test that fails and says so (and configuring warns): the suite keeps running
# for everyone else, and `ctest -L case` shows the untested case. The globs re-run at build time
# (CONFIGURE_DEPENDS), so a new case or expected file is picked up without re-running cmake.
file(GLOB_RECURSE vca_case_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.toml)
file(GLOB_RECURSE vca_expected_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.expected.json)
list(FILTER vca_case_files EXCLUDE REGEX "^materials/")
list(SORT vca_case_files)

foreach(rel IN LISTS vca_case_files)
  string(REGEX REPLACE "\\.toml$" "" stem "${rel}")
  string(REPLACE "/" "." name "${stem}")
  set(case_file ${CMAKE_CURRENT_SOURCE_DIR}/${rel})
  set(expected ${CMAKE_CURRENT_SOURCE_DIR}/${stem}.expected.json)
  if(EXISTS ${expected})
    add_test(NAME case.${name}
             COMMAND case_check --vca $<TARGET_FILE:vca> --case ${case_file} --expected ${expected}
                     --out ${CMAKE_CURRENT_BINARY_DIR}/out/${stem})
  else()
    message(WARNING "cases/${rel} has no expected file cases/${stem}.expected.json: test case.${name} fails")
    add_test(NAME case.${name} COMMAND case_check --missing-expected ${case_file})
  endif()
  set_tests_properties(case.${name} PROPERTIES LABELS case TIMEOUT 120)
  list(REMOVE_ITEM vca_expected_files ${stem}.expected.json)
endforeach()

foreach(rel IN LISTS vca_expected_files)
  string(REGEX REPLACE "\\.expected\\.json$" "" stem "${rel}")
  string(REPLACE "/" "." name "${stem}")
  message(WARNING "cases/${rel} has no case file cases/${stem}.toml: test case.${name} fails")
  add_test(NAME case.${name} COMMAND ${CMAKE_COMMAND} -E echo "cases/${rel}: no case file cases/${stem}.toml")
  set_tests_properties(case.${name} PROPERTIES LABELS case WILL_FAIL TRUE)
endforeach()
