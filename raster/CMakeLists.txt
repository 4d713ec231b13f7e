# The raster pipeline: vertex stage, clipping, fixed-point setup, binning, tile rasterization,
# and the light-grid builder that rasterizes light volumes for it.
add_library(oitref_raster STATIC
    binner.cpp clipper.cpp draw_order.cpp executor.cpp geometry_stage.cpp light_grid_builder.cpp
    pipeline.cpp triangle_setup.cpp vertex_stage.cpp)
add_library(oitref::raster ALIAS oitref_raster)
target_link_libraries(oitref_raster PUBLIC oitref_shading PRIVATE TBB::tbb oitref_warnings oitref_opt)
set(OITREF_TILE_SIZE 64 CACHE STRING "Screen tile side in pixels (for the tile-size benchmark)")
target_compile_definitions(oitref_raster PUBLIC OITREF_TILE_SIZE=${OITREF_TILE_SIZE})
install(FILES binner.h clipper.h depth_order.h draw_order.h executor.h geometry_stage.h image.h
        light_grid_builder.h limits.h mesh.h
        pipeline.h tile_rasterizer.h triangle_setup.h vertex_stage.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/oitref/raster)
