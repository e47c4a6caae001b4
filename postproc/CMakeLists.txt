# postproc: see the issue that builds this module.

# vca_raster (Image, Font, PNG, ticks, strokes): the CPU raster pieces shared by render, design
# and dynamics. Self-contained in postproc/raster/.
add_subdirectory(raster)

# vca_render (issue 5): off-screen PNG images of the field (on vca_raster); OSMesa stays private to
# it. Self-contained in postproc/render/.
add_subdirectory(render)
