# One gtest executable per module (tests/<module>/test_*.cpp), labels unit | case | slow.
# support/: fixtures shared between the folders (vca_test_support) and case_check (cases/).
add_subdirectory(support)
add_subdirectory(common)
add_subdirectory(casefile)
add_subdirectory(mesh)
add_subdirectory(solver)
add_subdirectory(graphics)
add_subdirectory(postproc)
add_subdirectory(design)
add_subdirectory(dynamics)
add_subdirectory(app)
add_subdirectory(corpus)
