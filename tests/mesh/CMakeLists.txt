vca_add_gtest(test_mesh SOURCES test_cvca.cpp test_mesher.cpp DEPS vca::mesh vca::casefile)
