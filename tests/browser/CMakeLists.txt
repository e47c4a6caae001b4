# report.html in a real browser (issue 16): Debian's chromium, headless (scripts/install-deps).
# Label `browser`. Every test is SKIPPED (ctest: "Skipped", gtest: SKIPPED with the reason) when
# no chromium is found (VCA_CHROMIUM, else chromium / chromium-browser / google-chrome on PATH).
# One `vca run` of report_small.toml for all of them: the ctest fixture browser_run (the test
# BrowserRun.SmallCase, itself skipped without a browser), so the run is made once, not once per
# test process. The tests are listed here, not discovered, to attach the fixture.
add_executable(test_browser test_browser_report.cpp)
target_link_libraries(test_browser PRIVATE vca::common nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_browser PRIVATE VCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VCA_EXE="$<TARGET_FILE:vca>"
                                                VCA_BROWSER_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/report_run")
vca_set_warnings(test_browser)
add_dependencies(test_browser vca)
set(browser_tests
    BrowserRun.SmallCase
    BrowserReport.EveryImageDecodesAtItsSizeAndEverySectionIsThere
    BrowserReport.NoConsoleErrorsAndTheDetectorSeesOne
    BrowserReport.PrintsToPdfWithASanePageCount)
foreach(t IN LISTS browser_tests)
  add_test(NAME ${t} COMMAND test_browser --gtest_filter=${t} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${t} PROPERTIES LABELS browser SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" TIMEOUT 300)
  if(t STREQUAL "BrowserRun.SmallCase")
    set_tests_properties(${t} PROPERTIES FIXTURES_SETUP browser_run)
  else()
    set_tests_properties(${t} PROPERTIES FIXTURES_REQUIRED browser_run)
  endif()
endforeach()
