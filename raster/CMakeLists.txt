# The raster pipeline: vertex stage, clipping, fixed-point setup, binning, tile rasterization,
# and the light-grid builder that rasterizes light volumes for it.
add_library(oitref_raster STATIC
    binner.cpp clipper.cpp draw_order.cpp executor.cpp geometry_stage.cpp light_grid_builder.cpp
    lit_rows.cpp pipeline.cpp projection.cpp triangle_setup.cpp vertex_stage.cpp)
add_library(oitref::raster ALIAS oitref_raster)
find_package(hwy CONFIG REQUIRED)
target_link_libraries(oitref_raster PUBLIC oitref_shading PRIVATE TBB::tbb hwy::hwy oitref_warnings
                                                                   oitref_opt)
set(OITREF_TILE_SIZE 64 CACHE STRING "Screen tile side in pixels (for the tile-size benchmark)")
target_compile_definitions(oitref_raster PUBLIC OITREF_TILE_SIZE=${OITREF_TILE_SIZE})
# Every header: the installed oit/ headers include them (a hand-kept list missed new ones).
file(GLOB raster_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
install(FILES ${raster_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/oitref/raster)
