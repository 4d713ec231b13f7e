# Compositing operators, the strategy interface and options, the strategies and their registry,
# the renderer. Every .cpp here is a source, so that a new strategy is its file pair and one
# registry row (oit/README.md "Adding a strategy"). The installed headers are the interface: the
# renderer, the strategy interface and its options, the registry, compositing, the tolerance
# classes and the pixel probe; the strategies' own headers and the machinery they share stay
# private (the consumer test, tests/consumer, compiles every installed header on its own).
file(GLOB oit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(oit_headers compositing.h pixel_probe.h registry.h renderer.h strategy.h strategy_options.h
    tolerance.h)
add_library(oitref_oit STATIC ${oit_sources})
add_library(oitref::oit ALIAS oitref_oit)
# Google Highway: the SIMD row kernels (framebuffer_rows.cpp), compiled for every target it has.
find_package(hwy CONFIG REQUIRED)
target_link_libraries(oitref_oit PUBLIC oitref_raster PRIVATE hwy::hwy oitref_warnings oitref_opt)
install(FILES ${oit_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/oitref/oit)
