# graphics/: the three image libraries, on nothing above vca_mesh, so that design and dynamics
# draw their PNGs without linking vca_solver or vca_postproc (issue 11 point 2).
#   vca_raster (raster/): RGBA8 Image, TrueType text, PNG, anti-aliased strokes, 1-2-5 ticks; on vca_common.
#   vca_plot   (plot/):   2-D charts (line and scatter panels, legend) on vca_raster; pareto.png,
#                         the simulation plots, fit.png.
#   vca_render (render/): off-screen OSMesa images of a field on a TriMesh (flux density,
#                         saturation); on vca_mesh and vca_raster, OSMesa private.
add_subdirectory(raster)
add_subdirectory(plot)
add_subdirectory(render)
