# One gtest executable per module (tests/<module>/test_*.cpp), labels unit | case | slow.
add_subdirectory(common)
add_subdirectory(mesh)
add_subdirectory(solver)
add_subdirectory(graphics)
add_subdirectory(postproc)
add_subdirectory(design)
add_subdirectory(dynamics)
add_subdirectory(app)
