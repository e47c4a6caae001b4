# vca_report (issue 16): report.html from the files of a run directory (JSON, CSV, PNG). It reads
# files only, so it depends on vca_common alone: no solver, no case file (docs/architecture.md).
# The git commit is stamped at build time (cmake/VcaGitHash.cmake; version.cpp is rewritten only
# when the commit changes).
set(vca_version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(vca_git_hash
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/src/version.cpp.in
          -DOUT=${vca_version_cpp} -DVCA_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/VcaGitHash.cmake
  BYPRODUCTS ${vca_version_cpp}
  COMMENT "git commit for vca report" VERBATIM)
vca_add_module(report
  SOURCES src/report.cpp src/sections.cpp src/document.cpp src/html.cpp src/sha256.cpp ${vca_version_cpp}
  PUBLIC_DEPS vca::common
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
add_dependencies(vca_report vca_git_hash)
