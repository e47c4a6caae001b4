# vca_report (issue 16): SHA-256, base64 and PNG-size kernels against published vectors, and
# report.html from synthetic run directories (sections, embedded images, missing outputs).
vca_add_gtest(test_report SOURCES test_report.cpp test_report_kernels.cpp
              DEPS vca::report vca::raster nlohmann_json::nlohmann_json)
# The kernels are private (report/src/html.hpp): the test sees them through the source folder.
target_include_directories(test_report PRIVATE ${PROJECT_SOURCE_DIR}/report/src)
