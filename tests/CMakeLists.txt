# One gtest executable per module (tests/<module>/test_*.cpp), labels unit | case | slow.
add_subdirectory(common)
add_subdirectory(mesh)
