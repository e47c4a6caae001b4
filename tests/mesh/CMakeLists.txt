vca_add_gtest(test_mesh SOURCES test_cvca.cpp test_mesher.cpp test_mesh_bounds.cpp DEPS vca::mesh vca::casefile)
