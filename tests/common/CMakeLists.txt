vca_add_gtest(test_common SOURCES test_assert.cpp test_assert_off.cpp test_csv.cpp test_output_dir.cpp test_parallel.cpp
              DEPS vca::common)
