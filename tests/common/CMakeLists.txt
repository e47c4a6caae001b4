vca_add_gtest(test_common SOURCES test_csv.cpp test_output_dir.cpp test_parallel.cpp
              DEPS vca::common)
