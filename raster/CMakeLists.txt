# The raster pipeline: vertex stage, clipping, fixed-point setup, binning, tile rasterization,
# and the light-grid builder that rasterizes light volumes for it.
add_library(oitref_raster STATIC
    binner.cpp clipper.cpp draw_order.cpp executor.cpp geometry_stage.cpp light_grid_builder.cpp
    lit_rows.cpp pipeline.cpp projection.cpp simd_target.cpp texture_rows.cpp triangle_setup.cpp
    vertex_stage.cpp)
add_library(oitref::raster ALIAS oitref_raster)
find_package(hwy CONFIG REQUIRED)
target_link_libraries(oitref_raster PUBLIC oitref_shading PRIVATE TBB::tbb hwy::hwy oitref_warnings
                                                                   oitref_opt)
set(OITREF_TILE_SIZE 64 CACHE STRING "Screen tile side in pixels (for the tile-size benchmark)")
target_compile_definitions(oitref_raster PUBLIC OITREF_TILE_SIZE=${OITREF_TILE_SIZE})
# The headers of the interface a strategy is written against (the pipeline, the sink contract and
# the traversal, the geometry they carry), which the installed oit/ headers include; the
# executor, the light-grid builder, the SIMD target pin and the colour arrays stay private. The
# consumer test (tests/consumer) compiles every installed header, so a new include of a private
# one fails there.
set(raster_headers binner.h clipper.h counters.h depth_order.h draw_order.h fragment_sink.h
    geometry_stage.h image.h limits.h lit_rows.h mesh.h pipeline.h projection.h row_plane.h
    sample_pattern.h
    shaded_batch.h texture_rows.h tile_rasterizer.h triangle_setup.h vertex_stage.h worker_scratch.h)
install(FILES ${raster_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/oitref/raster)
