# postproc: see the issue that builds this module.

# vca_render (issue 5): off-screen PNG images of the field; OSMesa, stb and libpng stay private to
# it. Self-contained in postproc/render/.
add_subdirectory(render)
