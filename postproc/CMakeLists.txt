# postproc: see the issue that builds this module.

# vca_raster (Image, Font, PNG, ticks) and vca_plot (2-D charts): shared CPU raster pieces of
# render, design and dynamics. Self-contained in postproc/raster/ and postproc/plot/.
add_subdirectory(raster)
add_subdirectory(plot)

# vca_render (issue 5): off-screen PNG images of the field (on vca_raster); OSMesa stays private to
# it. Self-contained in postproc/render/.
add_subdirectory(render)
